// Ellipse fit in three steps:
//  1. the plane by PCA;
//  2. Fitzgibbon's direct ellipse fit in that plane: the conic a = (A, B, C, D, E, F) minimising
//     |D a|^2 (D's rows: x^2, xy, y^2, x, y, 1) subject to 4AC - B^2 = 1, which can only
//     return an ellipse. Following Halir & Flusser, the linear part (D, E, F) is eliminated
//     in closed form (it is the least-squares solution for given quadratic part), leaving a
//     3x3 eigenproblem whose one eigenvector with 4AC - B^2 > 0 is the answer; this avoids
//     the singular 6x6 constraint matrix of the original formulation. Coordinates are
//     centred and RMS-scaled first so the moments are well conditioned;
//  3. Levenberg-Marquardt on the true point-ellipse distances (fit/curve.cpp's exact closest
//     point) over centre, orientation (a rotation vector applied to the start frame) and the
//     two semi-axes. Each point contributes two residuals, its height above the ellipse's
//     plane and its signed in-plane distance to the ellipse, whose squares sum to its squared
//     distance: the 3-D distance itself, a hypot of the two, curves too sharply near zero
//     for Gauss-Newton, which then oscillates instead of converging. The algebraic fit is
//     biased towards small ellipses on noisy arcs; the geometric step removes that.
#include "fit/primitives/fit_ellipse.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "fit/primitives/centroid.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/primitives/levenberg_marquardt.h"
#include "fit/primitives/plane_frame.h"

namespace nvd::fit {
namespace {


struct Ellipse2d {
  Eigen::Vector2d centre;
  Eigen::Vector2d major_direction;  // unit
  double major, minor;
};

std::optional<Ellipse2d> directEllipse(const std::vector<Eigen::Vector2d>& xy) {
  const Eigen::Vector2d mean = centroidOf(xy);
  const double scale = rmsDistanceFrom(xy, mean);
  if (!(scale > 0.0)) return std::nullopt;
  Eigen::Matrix3d quadratic_moments = Eigen::Matrix3d::Zero(), mixed_moments = Eigen::Matrix3d::Zero(),
                  linear_moments = Eigen::Matrix3d::Zero();
  for (const auto& p : xy) {
    const Eigen::Vector2d q = (p - mean) / scale;
    const Eigen::Vector3d quadratic(q.x() * q.x(), q.x() * q.y(), q.y() * q.y());
    const Eigen::Vector3d linear(q.x(), q.y(), 1.0);
    quadratic_moments += quadratic * quadratic.transpose();
    mixed_moments += quadratic * linear.transpose();
    linear_moments += linear * linear.transpose();
  }
  // Linear part as a function of the quadratic part: (D, E, F) = elimination * (A, B, C).
  const Eigen::FullPivLU<Eigen::Matrix3d> linear_lu(linear_moments);
  if (!linear_lu.isInvertible()) return std::nullopt;  // collinear points
  const Eigen::Matrix3d elimination = -linear_lu.solve(mixed_moments.transpose());
  const Eigen::Matrix3d reduced = quadratic_moments + mixed_moments * elimination;
  // Multiply by the inverse of the constraint matrix [[0, 0, 2], [0, -1, 0], [2, 0, 0]].
  Eigen::Matrix3d system;
  system.row(0) = reduced.row(2) / 2.0;
  system.row(1) = -reduced.row(1);
  system.row(2) = reduced.row(0) / 2.0;
  const Eigen::EigenSolver<Eigen::Matrix3d> eigen(system);
  if (eigen.info() != Eigen::Success) return std::nullopt;
  int chosen = -1;
  double best_constraint = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = eigen.eigenvectors().col(i).real();
    const double constraint = (4.0 * v[0] * v[2] - v[1] * v[1]) / v.squaredNorm();
    if (constraint > best_constraint) {
      best_constraint = constraint;
      chosen = i;
    }
  }
  if (chosen < 0 || best_constraint < 1e-12) return std::nullopt;  // the best conic is no ellipse
  const Eigen::Vector3d quadratic = eigen.eigenvectors().col(chosen).real();
  const Eigen::Vector3d linear = elimination * quadratic;
  const double A = quadratic[0], B = quadratic[1], C = quadratic[2];
  const double D = linear[0], E = linear[1], F = linear[2];
  const double determinant = 4.0 * A * C - B * B;
  const Eigen::Vector2d centre((B * E - 2.0 * C * D) / determinant, (B * D - 2.0 * A * E) / determinant);
  const double value_at_centre = F + 0.5 * (D * centre.x() + E * centre.y());
  Eigen::Matrix2d form;
  form << A, B / 2.0, B / 2.0, C;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> axes(form);
  const Eigen::Vector2d lambda = axes.eigenvalues();
  // (p - c)^T form (p - c) = -value_at_centre; semi-axis^2 = -value_at_centre / lambda.
  const double squared0 = -value_at_centre / lambda[0], squared1 = -value_at_centre / lambda[1];
  if (!(squared0 > 0.0) || !(squared1 > 0.0)) return std::nullopt;  // imaginary ellipse
  const int major_index = squared0 >= squared1 ? 0 : 1;
  Ellipse2d ellipse;
  ellipse.centre = mean + scale * centre;
  ellipse.major = scale * std::sqrt(std::max(squared0, squared1));
  ellipse.minor = scale * std::sqrt(std::min(squared0, squared1));
  ellipse.major_direction = axes.eigenvectors().col(major_index).normalized();
  if (!ellipse.centre.allFinite() || !std::isfinite(ellipse.major) || !ellipse.major_direction.allFinite())
    return std::nullopt;
  return ellipse;
}

}  // namespace

std::optional<Curve> fitEllipse(const std::vector<Vec3d>& points) {
  const int n = int(points.size());
  if (n < 8) return std::nullopt;
  const std::optional<PlaneFrame> plane = pcaPlaneFrame(points);
  if (!plane) return std::nullopt;
  const Vec3d &axis_u = plane->u, &axis_v = plane->v, &plane_normal = plane->normal;
  const std::optional<Ellipse2d> start = directEllipse(plane->coordinates);
  if (!start || start->major > kMaxPrimitiveSize) return std::nullopt;

  const Vec3d start_x = start->major_direction.x() * axis_u + start->major_direction.y() * axis_v;
  // x = (centre, rotation vector of the start frame, major, minor).
  Eigen::VectorXd x(8);
  x.head<3>() = plane->pointAt(start->centre);
  x.segment<3>(3).setZero();
  x[6] = start->major;
  x[7] = std::max(start->minor, 1e-9);
  auto ellipseOf = [&](const Eigen::VectorXd& params) {
    const Eigen::Vector3d rotation_vector = params.segment<3>(3);
    const double angle = rotation_vector.norm();
    const Eigen::Matrix3d rotation = angle > 0.0
                                         ? Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix()
                                         : Eigen::Matrix3d::Identity();
    Curve e;
    e.type = CurveType::Ellipse;
    e.location = params.head<3>();
    e.x_direction = rotation * start_x;
    e.direction = rotation * plane_normal;
    e.radius = std::abs(params[6]);
    e.minor_radius = std::abs(params[7]);
    return e;
  };
  const ResidualFunction residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const Curve e = ellipseOf(params);
    const Vec3d y_direction = e.yDirection();
    for (int i = 0; i < n; ++i) {
      const Vec3d q = points[i] - e.location;
      const double height = q.dot(e.direction);
      const double x = q.dot(e.x_direction) / e.radius, y = q.dot(y_direction) / e.minor_radius;
      const double in_plane = curveDistance(e, points[i] - height * e.direction);
      r[2 * i] = x * x + y * y < 1.0 ? -in_plane : in_plane;
      r[2 * i + 1] = height;
    }
  };
  LmOptions options;
  options.max_iterations = 50;
  options.relative_tolerance = 1e-7;
  levenbergMarquardt(residuals, x, 2 * n, options);

  Curve ellipse = ellipseOf(x);
  if (ellipse.minor_radius > ellipse.radius) {  // the axes crossed during refinement
    std::swap(ellipse.radius, ellipse.minor_radius);
    ellipse.x_direction = ellipse.yDirection();
  }
  int largest = 0;
  ellipse.direction.cwiseAbs().maxCoeff(&largest);
  if (ellipse.direction[largest] < 0) ellipse.direction = -ellipse.direction;  // deterministic sign
  ellipse.direction.normalize();
  const Vec3d& normal = ellipse.direction;
  ellipse.x_direction = (ellipse.x_direction - ellipse.x_direction.dot(normal) * normal).normalized();
  if (!ellipse.location.allFinite() || !ellipse.direction.allFinite() || !ellipse.x_direction.allFinite() ||
      !std::isfinite(ellipse.radius) || !(ellipse.minor_radius > 0.0) || ellipse.radius > kMaxPrimitiveSize)
    return std::nullopt;
  return ellipse;
}

}  // namespace nvd::fit
