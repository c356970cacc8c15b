#include "core/kd_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nvd {

namespace {

// The float queries compare float squared distances of points, rounded a few ulps below
// the exact value, with exact box distances; a box is searched while it is within this
// relative margin of the bound so that rounding never prunes a point a linear scan would pick.
constexpr double kFloatPruneMargin = 1.0 + 1e-5;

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

double boxSquaredDistance(const float box_min[3], const float box_max[3], const Vec3f& q) {
  const double qd[3] = {q.x(), q.y(), q.z()};
  return boxSquaredDistance(box_min, box_max, qd);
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

bool closerOrLowerIndex(const std::pair<float, int>& a, const std::pair<float, int>& b) {
  return a.first < b.first || (a.first == b.first && a.second < b.second);
}

}  // namespace

KdTree::KdTree(const std::vector<Vec3f>& points) : original_index_(points.size()) {
  if (points.empty()) return;
  for (size_t i = 0; i < points.size(); ++i) original_index_[i] = int(i);
  nodes_.reserve(2 * (points.size() / kLeafSize + 1));
  build(0, uint32_t(points.size()), points);
  points_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) points_[i] = points[original_index_[i]];
}

int32_t KdTree::build(uint32_t begin, uint32_t end, const std::vector<Vec3f>& input) {
  const int32_t index = int32_t(nodes_.size());
  nodes_.emplace_back();
  Node node;
  for (int a = 0; a < 3; ++a) {
    node.box_min[a] = std::numeric_limits<float>::infinity();
    node.box_max[a] = -std::numeric_limits<float>::infinity();
  }
  for (uint32_t i = begin; i < end; ++i)
    for (int a = 0; a < 3; ++a) {
      const float x = input[original_index_[i]][a];
      node.box_min[a] = std::min(node.box_min[a], x);
      node.box_max[a] = std::max(node.box_max[a], x);
    }
  node.begin = begin;
  node.end = end;
  if (end - begin > kLeafSize) {
    // Median split on the widest axis keeps the tree balanced whatever the sampling.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (node.box_max[a] - node.box_min[a] > node.box_max[axis] - node.box_min[axis]) axis = a;
    const uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(original_index_.begin() + begin, original_index_.begin() + middle,
                     original_index_.begin() + end,
                     [&](int p, int q) { return input[p][axis] < input[q][axis]; });
    node.left = build(begin, middle, input);
    node.right = build(middle, end, input);
  }
  nodes_[index] = node;
  return index;
}

// ---- float queries with index tie-breaking -------------------------------------------------

void KdTree::searchK(int32_t index, const Vec3f& q, size_t k, int exclude,
                     std::vector<std::pair<float, int>>& best) const {
  const Node& node = nodes_[index];
  if (node.left < 0) {
    for (uint32_t i = node.begin; i < node.end; ++i) {
      const int p = original_index_[i];
      if (p == exclude) continue;
      const std::pair<float, int> candidate{(points_[i] - q).squaredNorm(), p};
      if (best.size() == k && !closerOrLowerIndex(candidate, best.back())) continue;
      best.insert(std::upper_bound(best.begin(), best.end(), candidate, closerOrLowerIndex), candidate);
      if (best.size() > k) best.pop_back();
    }
    return;
  }
  double near_distance = boxSquaredDistance(nodes_[node.left].box_min, nodes_[node.left].box_max, q);
  double far_distance = boxSquaredDistance(nodes_[node.right].box_min, nodes_[node.right].box_max, q);
  int32_t near_child = node.left, far_child = node.right;
  if (far_distance < near_distance) {
    std::swap(near_child, far_child);
    std::swap(near_distance, far_distance);
  }
  // <= keeps boxes at exactly the k-th distance: they may hold a tie with a lower index.
  auto worth = [&](double box_distance) {
    return best.size() < k || box_distance <= double(best.back().first) * kFloatPruneMargin;
  };
  if (worth(near_distance)) searchK(near_child, q, k, exclude, best);
  if (worth(far_distance)) searchK(far_child, q, k, exclude, best);
}

std::vector<std::pair<float, int>> KdTree::nearestK(const Vec3f& q, int k, int exclude) const {
  std::vector<std::pair<float, int>> best;
  if (nodes_.empty() || k <= 0) return best;
  best.reserve(size_t(k) + 1);
  searchK(0, q, size_t(k), exclude, best);
  return best;
}

std::pair<float, int> KdTree::nearest(const Vec3f& q, int exclude) const {
  const auto best = nearestK(q, 1, exclude);
  return best.empty() ? std::pair<float, int>{0.f, -1} : best[0];
}

void KdTree::searchWithin(int32_t index, const Vec3f& q, float radius_squared,
                          const std::function<void(int)>& visit) const {
  const Node& node = nodes_[index];
  if (boxSquaredDistance(node.box_min, node.box_max, q) > double(radius_squared) * kFloatPruneMargin) return;
  if (node.left < 0) {
    for (uint32_t i = node.begin; i < node.end; ++i)
      if ((points_[i] - q).squaredNorm() <= radius_squared) visit(original_index_[i]);
    return;
  }
  searchWithin(node.left, q, radius_squared, visit);
  searchWithin(node.right, q, radius_squared, visit);
}

void KdTree::forEachWithin(const Vec3f& q, float radius, const std::function<void(int)>& visit) const {
  if (nodes_.empty() || !(radius >= 0.f)) return;
  searchWithin(0, q, radius * radius, visit);
}

// ---- exact distances in double for the metrics ---------------------------------------------

void KdTree::searchDistance(int32_t index, const double q[3], double& best_squared, uint32_t& best_ordered) const {
  const Node& node = nodes_[index];
  if (node.left < 0) {
    for (uint32_t i = node.begin; i < node.end; ++i) {
      const double dx = points_[i].x() - q[0], dy = points_[i].y() - q[1], dz = points_[i].z() - q[2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (d < best_squared) {
        best_squared = d;
        best_ordered = i;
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
  if (left_distance < best_squared) searchDistance(near_child, q, best_squared, best_ordered);
  if (right_distance < best_squared) searchDistance(far_child, q, best_squared, best_ordered);
}

double KdTree::nearestDistance(const Vec3f& query) const {
  if (points_.empty()) return std::numeric_limits<double>::infinity();
  const double q[3] = {query.x(), query.y(), query.z()};
  double best_squared = std::numeric_limits<double>::infinity();
  uint32_t best_ordered = 0;
  searchDistance(0, q, best_squared, best_ordered);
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
  uint32_t best_ordered = 0;
  for (const Vec3f& p : from.points_) {
    const double q[3] = {p.x(), p.y(), p.z()};
    const Vec3f& hint = points_[best_ordered];
    const double dx = hint.x() - q[0], dy = hint.y() - q[1], dz = hint.z() - q[2];
    double best_squared = dx * dx + dy * dy + dz * dz;  // a true distance, so exact as a start
    searchDistance(0, q, best_squared, best_ordered);
    sum += std::sqrt(best_squared);
  }
  return sum / double(from.points_.size());
}

}  // namespace nvd
