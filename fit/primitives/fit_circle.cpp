// Circle fit in three steps, each giving the next a start inside its basin:
//  1. the plane by PCA (the arc's points span it; the normal is the least-scatter axis);
//  2. Pratt's algebraic circle in that plane: A (x^2 + y^2) + B x + C y + D = 0 minimised in
//     least squares subject to B^2 + C^2 - 4 A D = 1. That constraint is (2 A r)^2, so the
//     algebraic residual is scaled like a distance and, unlike Kasa's A = 1, it does not pull
//     the radius of a short noisy arc towards zero; it is a generalised eigenproblem M v =
//     eta N v whose wanted eigenvector is the one with v^T N v > 0 and the least
//     v^T M v / v^T N v (in centred, RMS-scaled coordinates for conditioning);
//  3. Levenberg-Marquardt on the true distances to the circle in space over centre, normal
//     (two tangent offsets of the start normal, renormalised) and radius. Each point gives
//     the two components of its offset from the circle (radial in-plane, along the normal),
//     whose squares sum to its squared distance and which stay smooth where it vanishes.
#include "fit/primitives/fit_circle.h"

#include <Eigen/Geometry>  // Vec3d::cross, used by Curve::yDirection
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "fit/primitives/centroid.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/primitives/levenberg_marquardt.h"
#include "fit/primitives/plane_frame.h"

namespace nvd::fit {
namespace {


struct Circle2d {
  Eigen::Vector2d centre;
  double radius;
};

std::optional<Circle2d> prattCircle(const std::vector<Eigen::Vector2d>& xy) {
  const Eigen::Vector2d mean = centroidOf(xy);
  const double scale = rmsDistanceFrom(xy, mean);
  if (!(scale > 0.0)) return std::nullopt;
  Eigen::Matrix4d moments = Eigen::Matrix4d::Zero();
  for (const auto& p : xy) {
    const Eigen::Vector2d q = (p - mean) / scale;
    const Eigen::Vector4d row(q.squaredNorm(), q.x(), q.y(), 1.0);
    moments += row * row.transpose();
  }
  moments /= double(xy.size());
  Eigen::Matrix4d constraint = Eigen::Matrix4d::Zero();
  constraint(0, 3) = constraint(3, 0) = -2.0;
  constraint(1, 1) = constraint(2, 2) = 1.0;
  Eigen::Matrix4d constraint_inverse = Eigen::Matrix4d::Zero();
  constraint_inverse(0, 3) = constraint_inverse(3, 0) = -0.5;
  constraint_inverse(1, 1) = constraint_inverse(2, 2) = 1.0;
  const Eigen::EigenSolver<Eigen::Matrix4d> eigen(constraint_inverse * moments);
  if (eigen.info() != Eigen::Success) return std::nullopt;
  double best_cost = std::numeric_limits<double>::infinity();
  Eigen::Vector4d best = Eigen::Vector4d::Zero();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector4d v = eigen.eigenvectors().col(i).real();
    const double norm = v.dot(constraint * v);
    if (!(norm > 1e-14 * v.squaredNorm())) continue;
    const double cost = v.dot(moments * v) / norm;
    if (cost < best_cost) {
      best_cost = cost;
      best = v;
    }
  }
  const double a = best[0];
  if (!(std::abs(a) > 0.0)) return std::nullopt;
  const double discriminant = best[1] * best[1] + best[2] * best[2] - 4.0 * a * best[3];
  if (!(discriminant > 0.0)) return std::nullopt;
  Circle2d circle;
  circle.centre = mean + scale * Eigen::Vector2d(-best[1] / (2 * a), -best[2] / (2 * a));
  circle.radius = scale * std::sqrt(discriminant) / (2 * std::abs(a));
  if (!circle.centre.allFinite() || !std::isfinite(circle.radius)) return std::nullopt;
  return circle;
}

}  // namespace

std::optional<Curve> fitCircle(const std::vector<Vec3d>& points) {
  const int n = int(points.size());
  if (n < 5) return std::nullopt;
  const std::optional<PlaneFrame> plane = pcaPlaneFrame(points);
  if (!plane) return std::nullopt;
  const Vec3d &axis_u = plane->u, &axis_v = plane->v, &start_normal = plane->normal;
  const std::optional<Circle2d> start = prattCircle(plane->coordinates);
  if (!start || start->radius > kMaxPrimitiveSize) return std::nullopt;

  // x = (centre, two tangent offsets of the normal, radius).
  Eigen::VectorXd x(6);
  x.head<3>() = plane->pointAt(start->centre);
  x[3] = x[4] = 0.0;
  x[5] = start->radius;
  auto normalOf = [&](const Eigen::VectorXd& params) {
    return Vec3d(start_normal + params[3] * axis_u + params[4] * axis_v).normalized();
  };
  const ResidualFunction residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const Vec3d centre = params.head<3>();
    const Vec3d normal = normalOf(params);
    for (int i = 0; i < n; ++i) {
      const Vec3d q = points[i] - centre;
      const double height = q.dot(normal);
      r[2 * i] = (q - height * normal).norm() - params[5];
      r[2 * i + 1] = height;
    }
  };
  LmOptions options;
  options.max_iterations = 60;
  levenbergMarquardt(residuals, x, 2 * n, options);

  Curve circle;
  circle.type = CurveType::Circle;
  circle.location = x.head<3>();
  circle.radius = std::abs(x[5]);
  Vec3d normal = normalOf(x);
  int largest = 0;
  normal.cwiseAbs().maxCoeff(&largest);
  if (normal[largest] < 0) normal = -normal;  // deterministic sign
  circle.direction = normal;
  Vec3d x_direction = axis_u - axis_u.dot(normal) * normal;
  if (x_direction.norm() < 1e-6) x_direction = axis_v - axis_v.dot(normal) * normal;
  circle.x_direction = x_direction.normalized();
  if (!circle.location.allFinite() || !circle.direction.allFinite() || !circle.x_direction.allFinite() ||
      !std::isfinite(circle.radius) || !(circle.radius > 0.0) || circle.radius > kMaxPrimitiveSize)
    return std::nullopt;
  return circle;
}

}  // namespace nvd::fit
