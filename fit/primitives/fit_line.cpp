// Line fit. The sum of squared orthogonal distances to a line through c with direction d is
// sum |p - c|^2 - d^T S d (S the scatter about c), minimised by c = the centroid and d the
// scatter's principal eigenvector: the PCA line is already the geometric optimum, so no
// iterative refinement is needed.
#include "fit/primitives/fit_line.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "fit/primitives/centroid.h"

namespace nvd::fit {

std::optional<Curve> fitLine(const std::vector<Vec3d>& points) {
  if (points.size() < 3) return std::nullopt;
  const Vec3d centroid = centroidOf(points);
  if (!centroid.allFinite()) return std::nullopt;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3d& p : points) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  if (eigen.info() != Eigen::Success) return std::nullopt;
  const double spread = eigen.eigenvalues()(2);  // sum of squared extents along the line
  const double mean_squared_extent = spread / double(points.size());
  if (!(mean_squared_extent > 1e-24)) return std::nullopt;  // coincident points (1e-12 apart)
  Vec3d direction = eigen.eigenvectors().col(2).normalized();
  // A deterministic sign: the largest component positive.
  int largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction[largest] < 0) direction = -direction;
  Curve line;
  line.type = CurveType::Line;
  line.location = centroid;
  line.direction = direction;
  line.x_direction = eigen.eigenvectors().col(1).normalized();
  line.x_direction = (line.x_direction - line.x_direction.dot(direction) * direction).normalized();
  if (!line.direction.allFinite() || !line.x_direction.allFinite()) return std::nullopt;
  return line;
}

}  // namespace nvd::fit
