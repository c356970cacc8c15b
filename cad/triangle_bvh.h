#pragma once
// Closest point on a triangle soup, with the feature of the triangle it lies on (a vertex,
// an edge or the interior), through a bounding-volume hierarchy (median split on the
// longest centroid axis, 4 triangles per leaf). Queries take an optional hint triangle,
// whose distance seeds the pruning bound: neighbouring grid nodes share their closest
// triangle almost always, so a hint makes the traversal touch few boxes. The result is
// exact (the hint only bounds, it never decides).
#include <Eigen/Core>
#include <vector>

#include "core/closest_point_on_triangle.h"
#include "core/geometry.h"

namespace nvd::cad {

class TriangleBvh {
 public:
  struct Hit {
    int triangle = -1;
    double squared_distance = 0.0;
    Vec3d point = Vec3d::Zero();
    TriangleRegion region = TriangleRegion::Interior;
  };

  TriangleBvh(const std::vector<Vec3d>& vertices, const std::vector<Eigen::Vector3i>& triangles);
  // relative_slack > 0 gives an approximate answer: boxes are skipped unless they could
  // hold a point closer than best / (1 + slack), so the returned distance is at most
  // (1 + slack) times the true one. 0 is exact.
  Hit closest(const Vec3d& p, int hint_triangle = -1, double relative_slack = 0.0) const;
  size_t triangleCount() const { return triangles_.size(); }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int first = 0, count = 0;  // leaf: triangle range in order_; inner: count == 0
    int left = -1, right = -1;
  };
  int build(int first, int count, std::vector<Vec3d>& centroids);
  double boxSquaredDistance(const Node& n, const Vec3d& p) const;

  const std::vector<Vec3d>& vertices_;
  const std::vector<Eigen::Vector3i>& triangles_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace nvd::cad
