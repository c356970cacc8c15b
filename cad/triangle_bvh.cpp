#include "cad/triangle_bvh.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace nvd::cad {

TriangleBvh::TriangleBvh(const std::vector<Vec3d>& vertices, const std::vector<Eigen::Vector3i>& triangles)
    : vertices_(vertices), triangles_(triangles) {
  order_.resize(triangles.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Vec3d> centroids(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
    centroids[t] = (vertices[triangles[t][0]] + vertices[triangles[t][1]] + vertices[triangles[t][2]]) / 3.0;
  nodes_.reserve(2 * triangles.size() / 4 + 2);
  if (!triangles.empty()) build(0, int(triangles.size()), centroids);
}

int TriangleBvh::build(int first, int count, std::vector<Vec3d>& centroids) {
  const int index = int(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.lo = Vec3d::Constant(std::numeric_limits<double>::infinity());
  node.hi = -node.lo;
  Vec3d clo = node.lo, chi = node.hi;
  for (int i = first; i < first + count; ++i) {
    const auto& t = triangles_[order_[i]];
    for (int k = 0; k < 3; ++k) {
      node.lo = node.lo.cwiseMin(vertices_[t[k]]);
      node.hi = node.hi.cwiseMax(vertices_[t[k]]);
    }
    clo = clo.cwiseMin(centroids[order_[i]]);
    chi = chi.cwiseMax(centroids[order_[i]]);
  }
  if (count <= 4) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  int axis;
  (chi - clo).maxCoeff(&axis);
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
  node.left = build(first, mid - first, centroids);
  node.right = build(mid, first + count - mid, centroids);
  nodes_[index] = node;
  return index;
}

double TriangleBvh::boxSquaredDistance(const Node& n, const Vec3d& p) const {
  const Vec3d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0);
  return d.squaredNorm();
}

TriangleBvh::Hit TriangleBvh::closest(const Vec3d& p, int hint_triangle, double relative_slack) const {
  const double shrink = 1.0 / ((1.0 + relative_slack) * (1.0 + relative_slack));
  Hit best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  auto test = [&](int t) {
    const auto& tri = triangles_[t];
    const auto c = closestPointOnTriangle(p, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
    const double d2 = (c.point - p).squaredNorm();
    if (d2 < best.squared_distance) best = {t, d2, c.point, c.region};
  };
  if (hint_triangle >= 0 && hint_triangle < int(triangles_.size())) test(hint_triangle);
  if (nodes_.empty()) return best;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (boxSquaredDistance(n, p) >= best.squared_distance * shrink) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) test(order_[i]);
      continue;
    }
    const double dl = boxSquaredDistance(nodes_[n.left], p), dr = boxSquaredDistance(nodes_[n.right], p);
    // Push the farther child first so the nearer one is searched first.
    const double bound = best.squared_distance * shrink;
    if (dl < dr) {
      if (dr < bound) stack[top++] = n.right;
      if (dl < bound) stack[top++] = n.left;
    } else {
      if (dl < bound) stack[top++] = n.left;
      if (dr < bound) stack[top++] = n.right;
    }
  }
  return best;
}

}  // namespace nvd::cad
