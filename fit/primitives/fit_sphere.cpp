// Sphere fit. |p - c|^2 = r^2 rewrites as |p|^2 = 2 c.p + (r^2 - |c|^2), linear in
// (c, k = r^2 - |c|^2): an algebraic least-squares solve that needs no start, is exact on
// exact data, and degenerates (singular normal equations) exactly when the points are
// coplanar, i.e. when no sphere is determined. It weights points by ~r |distance| rather
// than by distance, so Levenberg-Marquardt on the geometric residuals |p - c| - r then
// polishes it. The points are centred and scaled first so that the 4x4 system is well
// conditioned at any position and size.
#include "fit/primitives/fit_sphere.h"

#include <Eigen/Dense>
#include <cmath>

#include "fit/primitives/centroid.h"
#include "fit/primitives/fit_plane.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/primitives/levenberg_marquardt.h"

namespace nvd::fit {
namespace {

constexpr size_t kMinPoints = 6;
constexpr size_t kMaxRefinePoints = 8192;
// Smallest/largest eigenvalue of the scaled normal equations below which the points are
// taken as coplanar.
constexpr double kMinConditioning = 1e-10;

}  // namespace

std::optional<Surface> fitSphere(const FitPoints& input) {
  const size_t n = input.size();
  if (n < kMinPoints) return std::nullopt;
  const Vec3d centroid = centroidOf(input.points);
  const double scale = rmsDistanceFrom(input.points, centroid);
  if (!std::isfinite(scale) || scale < 1e-12) return std::nullopt;

  // Algebraic fit in centred, unit-RMS coordinates q: rows (2 q, 1) . (c, k) = |q|^2.
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (const Vec3d& p : input.points) {
    const Vec3d q = (p - centroid) / scale;
    const Eigen::Vector4d row(2 * q.x(), 2 * q.y(), 2 * q.z(), 1.0);
    normal += row * row.transpose();
    rhs += row * q.squaredNorm();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(normal);
  const Eigen::Vector4d spread = eigen.eigenvalues();
  if (eigen.info() != Eigen::Success || !(spread[0] > kMinConditioning * spread[3])) return std::nullopt;
  const Eigen::Vector4d solution =
      eigen.eigenvectors() * (eigen.eigenvectors().transpose() * rhs).cwiseQuotient(spread);
  const Vec3d centre_scaled = solution.head<3>();
  const double radius_squared_scaled = solution[3] + centre_scaled.squaredNorm();
  if (!(radius_squared_scaled > 0)) return std::nullopt;

  // Geometric refinement on (an even subsample of) all points.
  const std::vector<size_t> refine = strideSubsample(n, kMaxRefinePoints);
  Eigen::VectorXd x(4);
  x << centroid + scale * centre_scaled, scale * std::sqrt(radius_squared_scaled);
  const auto residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const Vec3d centre = params.head<3>();
    for (size_t i = 0; i < refine.size(); ++i)
      r[Eigen::Index(i)] = (input.points[refine[i]] - centre).norm() - params[3];
  };
  LmOptions options;
  options.max_iterations = 40;
  options.relative_tolerance = 1e-9;
  levenbergMarquardt(residuals, x, int(refine.size()), options);
  if (!x.allFinite()) return std::nullopt;

  Surface sphere;
  sphere.type = SurfaceType::Sphere;
  sphere.location = x.head<3>();
  sphere.radius = std::abs(x[3]);
  if (!(sphere.radius > 1e-12) || sphere.radius > kMaxPrimitiveSize || sphere.location.norm() > 2 * kMaxPrimitiveSize)
    return std::nullopt;
  // Frame: the centroid's direction from the centre is -x_direction (u = pi, v = 0).
  const Vec3d towards_points = centroid - sphere.location;
  if (towards_points.norm() > 1e-6 * sphere.radius) {
    sphere.x_direction = -towards_points.normalized();
    sphere.axis = sphere.x_direction.unitOrthogonal();
    const Vec3d z_rejected = Vec3d::UnitZ() - sphere.x_direction * sphere.x_direction.z();
    if (z_rejected.norm() > 1e-3) sphere.axis = z_rejected.normalized();
  } else {
    sphere.axis = Vec3d::UnitZ();
    sphere.x_direction = Vec3d::UnitX();
  }
  orthonormalizeFrame(sphere);
  return sphere;
}

}  // namespace nvd::fit
