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

double boxBoxSquaredDistance(const float a_min[3], const float a_max[3], const float b_min[3],
                             const float b_max[3]) {
  double sum = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double gap = std::max({0.0, double(a_min[a]) - b_max[a], double(b_min[a]) - a_max[a]});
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

void KdTree::search(int32_t index, const double q[3], double& best_squared, uint32_t& best_index) const {
  const Node& node = nodes_[index];
  if (node.left < 0) {
    for (uint32_t i = node.begin; i < node.end; ++i) {
      const double dx = points_[i].x() - q[0], dy = points_[i].y() - q[1], dz = points_[i].z() - q[2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d < best_squared) {
        best_squared = d;
        best_index = i;
      }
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
  if (left_distance < best_squared) search(near_child, q, best_squared, best_index);
  if (right_distance < best_squared) search(far_child, q, best_squared, best_index);
}

double KdTree::nearestDistance(const Vec3f& query) const {
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  const double q[3] = {query.x(), query.y(), query.z()};
  double best_squared = std::numeric_limits<double>::infinity();
  uint32_t best_index = 0;
  search(0, q, best_squared, best_index);
  return std::sqrt(best_squared);
}

void KdTree::collectCover(int32_t index, int depth, std::vector<int32_t>& cover) const {
  const Node& node = nodes_[index];
  if (node.left < 0 || depth == 2) {
    cover.push_back(index);
    return;
  }
  collectCover(node.left, depth + 1, cover);
  collectCover(node.right, depth + 1, cover);
}

double KdTree::meanDistanceLowerBoundFrom(const KdTree& from) const {
  if (from.points_.empty()) return 0.0;
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  std::vector<int32_t> cover;
  collectCover(0, 0, cover);
  double sum = 0.0;
  for (const Node& leaf : from.nodes_) {
    if (leaf.left >= 0) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (int32_t c : cover)
      nearest = std::min(nearest, boxBoxSquaredDistance(leaf.box_min, leaf.box_max, nodes_[c].box_min, nodes_[c].box_max));
    sum += std::sqrt(nearest) * double(leaf.end - leaf.begin);
  }
  return sum / double(from.points_.size());
}

double KdTree::meanNearestDistanceFrom(const KdTree& from) const {
  if (from.points_.empty()) return 0.0;
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  uint32_t best_index = 0;
  for (const Vec3f& p : from.points_) {
    const double q[3] = {p.x(), p.y(), p.z()};
    const Vec3f& hint = points_[best_index];
    const double dx = hint.x() - q[0], dy = hint.y() - q[1], dz = hint.z() - q[2];
    double best_squared = dx * dx + dy * dy + dz * dz;  // a true distance, so exact as a start
    search(0, q, best_squared, best_index);
    sum += std::sqrt(best_squared);
  }
  return sum / double(from.points_.size());
}

}  // namespace nvd::eval
