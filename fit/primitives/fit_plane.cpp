// Plane fit by PCA: the plane through the centroid minimising the sum of squared
// orthogonal distances has the covariance's least eigenvector as its normal (the implicit
// a x + b y + c z = 1 form would instead minimise an algebraic error that depends on where
// the origin is, and fails for planes through it). The same local PCA on k nearest
// neighbours gives the normals the curved fitters' initialisations need when the input
// has none.
#include "fit/primitives/fit_plane.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/kd_tree.h"
#include "fit/primitives/centroid.h"

namespace nvd::fit {
namespace {

// Relative spread below which points count as coincident (all eigenvalues) or collinear
// (the middle one), against the largest eigenvalue / squared canonical scale.
constexpr double kCollinearRatio = 1e-10;
constexpr double kCoincidentVariance = 1e-20;

}  // namespace

std::optional<Surface> fitPlane(const FitPoints& input) {
  const size_t n = input.size();
  if (n < 3) return std::nullopt;
  const Vec3d centroid = centroidOf(input.points);
  if (!centroid.allFinite()) return std::nullopt;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3d& p : input.points) {
    const Vec3d d = p - centroid;
    covariance += d * d.transpose();
  }
  covariance /= double(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  if (eigen.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d spread = eigen.eigenvalues();  // ascending
  if (!(spread[2] > kCoincidentVariance) || !(spread[1] > kCollinearRatio * spread[2])) return std::nullopt;
  Surface plane;
  plane.type = SurfaceType::Plane;
  plane.location = centroid;
  plane.axis = eigen.eigenvectors().col(0).normalized();
  plane.x_direction = eigen.eigenvectors().col(2);
  orthonormalizeFrame(plane);
  return plane;
}

std::vector<size_t> strideSubsample(size_t count, size_t max_count) {
  std::vector<size_t> indices;
  if (count == 0 || max_count == 0) return indices;
  const size_t kept = std::min(count, max_count);
  indices.reserve(kept);
  for (size_t i = 0; i < kept; ++i) indices.push_back(size_t((double(i) + 0.5) * double(count) / double(kept)));
  return indices;
}

std::vector<Vec3d> estimatePcaNormals(const std::vector<Vec3d>& cloud, const std::vector<Vec3d>& queries,
                                      int neighbours) {
  std::vector<Vec3d> normals(queries.size(), Vec3d::Zero());
  if (cloud.size() < 3 || neighbours < 3) return normals;
  std::vector<Vec3f> cloud_float;
  cloud_float.reserve(cloud.size());
  for (const Vec3d& p : cloud) cloud_float.push_back(p.cast<float>());
  const KdTree tree(cloud_float);
  for (size_t q = 0; q < queries.size(); ++q) {
    const auto nearest = tree.nearestK(queries[q].cast<float>(), neighbours);
    if (nearest.size() < 3) continue;
    Vec3d mean = Vec3d::Zero();
    for (const auto& [distance_squared, index] : nearest) mean += cloud[size_t(index)];
    mean /= double(nearest.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& [distance_squared, index] : nearest) {
      const Vec3d d = cloud[size_t(index)] - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    const Eigen::Vector3d spread = eigen.eigenvalues();
    if (eigen.info() != Eigen::Success || !(spread[1] > kCollinearRatio * spread[2])) continue;
    normals[q] = eigen.eigenvectors().col(0).normalized();
  }
  return normals;
}

}  // namespace nvd::fit
