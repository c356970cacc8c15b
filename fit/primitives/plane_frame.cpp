// The plane through the centroid minimising the squared orthogonal distances has the
// scatter's least eigenvector as its normal; u, the most-spread direction, makes the 2-D
// coordinates' first axis the one along which an arc extends.
#include "fit/primitives/plane_frame.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "fit/primitives/centroid.h"

namespace nvd::fit {

std::optional<PlaneFrame> pcaPlaneFrame(const std::vector<Vec3d>& points) {
  const int n = int(points.size());
  if (n == 0) return std::nullopt;
  PlaneFrame frame;
  frame.origin = centroidOf(points);
  if (!frame.origin.allFinite()) return std::nullopt;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3d& p : points) scatter += (p - frame.origin) * (p - frame.origin).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(scatter);
  if (pca.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d spread = pca.eigenvalues();  // ascending
  if (!(spread(2) / n > 1e-24)) return std::nullopt;          // coincident
  if (!(spread(1) > 1e-12 * spread(2))) return std::nullopt;  // collinear: no plane
  frame.u = pca.eigenvectors().col(2).normalized();
  frame.normal = pca.eigenvectors().col(0).normalized();
  frame.v = frame.normal.cross(frame.u);
  frame.coordinates.resize(points.size());
  for (int i = 0; i < n; ++i) {
    const Vec3d q = points[i] - frame.origin;
    frame.coordinates[i] = {q.dot(frame.u), q.dot(frame.v)};
  }
  return frame;
}

}  // namespace nvd::fit
