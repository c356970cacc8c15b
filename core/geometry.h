#pragma once
// Plain geometric containers shared by every stage. Coordinates are float: they are what
// the GPU consumes and what the point files hold; fitting promotes to double locally.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

namespace nvd {

using Vec3f = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;

struct PointCloud {
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;  // empty, or one per point
  bool hasNormals() const { return !normals.empty() && normals.size() == points.size(); }
  size_t size() const { return points.size(); }
};

struct TriangleMesh {
  std::vector<Vec3f> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

struct BoundingBox {
  Vec3d min = Vec3d::Constant(std::numeric_limits<double>::infinity());
  Vec3d max = Vec3d::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.x() <= max.x()); }
  Vec3d center() const { return 0.5 * (min + max); }
  double diagonal() const { return empty() ? 0.0 : (max - min).norm(); }
};

}  // namespace nvd
