#include "normals/local_quadric.h"

#include <cmath>

namespace nvd::normals {

std::optional<HeightQuadric> fitHeightQuadric(const std::vector<Vec3f>& points, const std::vector<int>& members,
                                              const Vec3d& origin, const Eigen::Matrix3d& frame) {
  if (members.size() < 6) return std::nullopt;
  HeightQuadric quadric;
  quadric.origin = origin;
  quadric.frame = frame;
  Eigen::MatrixXd A(members.size(), 6);
  Eigen::VectorXd h(members.size());
  for (size_t r = 0; r < members.size(); ++r) {
    const Vec3d q = quadric.local(points[members[r]].cast<double>());
    A.row(r) << q[1] * q[1], q[1] * q[2], q[2] * q[2], q[1], q[2], 1.0;
    h[r] = q[0];
  }
  quadric.c = A.colPivHouseholderQr().solve(h);
  if (!quadric.c.allFinite()) return std::nullopt;
  return quadric;
}

Eigen::Matrix3d frameAround(const Vec3d& normal) {
  const Vec3d helper = std::abs(normal.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  const Vec3d u = normal.cross(helper).normalized();
  Eigen::Matrix3d frame;
  frame << normal, u, normal.cross(u);
  return frame;
}

}  // namespace nvd::normals
