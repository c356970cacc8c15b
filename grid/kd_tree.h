#pragma once
// A static 3-D kd-tree over points for the CPU references (nearest point, k nearest, all
// within a radius). Ties are broken by point index so queries are deterministic.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace nvd::grid {

class KdTree {
 public:
  explicit KdTree(const std::vector<Vec3f>& points);

  // (squared distance, index) of the nearest point; exclude: an index to skip or -1.
  std::pair<float, int> nearest(const Vec3f& q, int exclude = -1) const;
  // The k nearest (ascending by distance, then index), skipping `exclude`.
  std::vector<std::pair<float, int>> nearestK(const Vec3f& q, int k, int exclude = -1) const;
  // Calls visit(index) for every point with |p - q| <= radius.
  void forEachWithin(const Vec3f& q, float radius, const std::function<void(int)>& visit) const;

 private:
  struct Node {
    int begin, end;   // range in order_
    int left, right;  // children, -1 for a leaf
    int axis;
    float split;
  };
  int build(int begin, int end, int depth);

  const std::vector<Vec3f>& points_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace nvd::grid
