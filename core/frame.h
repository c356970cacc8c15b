#pragma once
// The canonical frame every stage works in: bounding-box centre at the origin and
// bounding-box diagonal 1.6, so the part sits well inside the grid cube [-1,1]^3 (the
// authors' test normalisation; see docs/architecture.md). The transform is kept so that
// every output can be written back in the user's units.
#include "core/geometry.h"

namespace nvd {

struct CanonicalFrame {
  static constexpr double kDiagonal = 1.6;

  Vec3d center = Vec3d::Zero();  // user-space bbox centre
  double scale = 1.0;            // canonical = (user - center) * scale

  static CanonicalFrame fromBoundingBox(const BoundingBox& box);
  static CanonicalFrame fromPoints(const std::vector<Vec3f>& points);

  Vec3d toCanonical(const Vec3d& user) const { return (user - center) * scale; }
  Vec3d toUser(const Vec3d& canonical) const { return canonical / scale + center; }
  double lengthToUser(double canonical_length) const { return canonical_length / scale; }

  void apply(PointCloud& cloud) const;    // user -> canonical, in place
  void apply(TriangleMesh& mesh) const;   // user -> canonical, in place
};

}  // namespace nvd
