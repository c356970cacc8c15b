#include "eval/kdtree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nvd::eval {

namespace {

double boxSquaredDistance(const float box_min[3], const float box_max[3], const double q[3]) {
  double sum = 0.0;
  for (int a = 0; a < 3; ++a) {
    double gap = 0.0;
    if (q[a] < box_min[a]) gap = box_min[a] - q[a];
    else if (q[a] > box_max[a]) gap = q[a] - box_max[a];
    sum += gap * gap;
  }
  return sum;
}

}  // namespace

KdTree::KdTree(const std::vector<Vec3f>& points) : points_(points) {
  if (points_.empty()) return;
  nodes_.reserve(2 * (points_.size() / kLeafSize + 1));
  build(0, uint32_t(points_.size()));
}

int32_t KdTree::build(uint32_t begin, uint32_t end) {
  const int32_t index = int32_t(nodes_.size());
  nodes_.emplace_back();
  Node node;
  for (int a = 0; a < 3; ++a) {
    node.box_min[a] = std::numeric_limits<float>::infinity();
    node.box_max[a] = -std::numeric_limits<float>::infinity();
  }
  for (uint32_t i = begin; i < end; ++i)
    for (int a = 0; a < 3; ++a) {
      node.box_min[a] = std::min(node.box_min[a], points_[i][a]);
      node.box_max[a] = std::max(node.box_max[a], points_[i][a]);
    }
  node.begin = begin;
  node.end = end;
  if (end - begin > kLeafSize) {
    // Median split on the widest axis keeps the tree balanced whatever the sampling.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (node.box_max[a] - node.box_min[a] > node.box_max[axis] - node.box_min[axis]) axis = a;
    const uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(points_.begin() + begin, points_.begin() + middle, points_.begin() + end,
                     [axis](const Vec3f& p, const Vec3f& q) { return p[axis] < q[axis]; });
    node.left = build(begin, middle);
    node.right = build(middle, end);
  }
  nodes_[index] = node;
  return index;
}

void KdTree::search(int32_t index, const double q[3], double& best_squared) const {
  const Node& node = nodes_[index];
  if (node.left < 0) {
    for (uint32_t i = node.begin; i < node.end; ++i) {
      const double dx = points_[i].x() - q[0], dy = points_[i].y() - q[1], dz = points_[i].z() - q[2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d < best_squared) best_squared = d;
    }
    return;
  }
  const Node& left = nodes_[node.left];
  const Node& right = nodes_[node.right];
  double left_distance = boxSquaredDistance(left.box_min, left.box_max, q);
  double right_distance = boxSquaredDistance(right.box_min, right.box_max, q);
  int32_t near_child = node.left, far_child = node.right;
  if (right_distance < left_distance) {
    std::swap(near_child, far_child);
    std::swap(left_distance, right_distance);
  }
  if (left_distance < best_squared) search(near_child, q, best_squared);
  if (right_distance < best_squared) search(far_child, q, best_squared);
}

double KdTree::nearestDistance(const Vec3f& query) const {
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  const double q[3] = {query.x(), query.y(), query.z()};
  double best_squared = std::numeric_limits<double>::infinity();
  search(0, q, best_squared);
  return std::sqrt(best_squared);
}

}  // namespace nvd::eval
