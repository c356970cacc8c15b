#include "grid/kd_tree.h"

#include <algorithm>

namespace nvd::grid {

namespace {
constexpr int kLeafSize = 8;

bool before(const std::pair<float, int>& a, const std::pair<float, int>& b) {
  return a.first < b.first || (a.first == b.first && a.second < b.second);
}
}  // namespace

KdTree::KdTree(const std::vector<Vec3f>& points) : points_(points), order_(points.size()) {
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = int(i);
  if (!order_.empty()) build(0, int(order_.size()), 0);
}

int KdTree::build(int begin, int end, int depth) {
  const int id = int(nodes_.size());
  nodes_.push_back({begin, end, -1, -1, 0, 0.f});
  if (end - begin <= kLeafSize) return id;
  Vec3f lo = points_[order_[begin]], hi = lo;
  for (int i = begin; i < end; ++i) {
    lo = lo.cwiseMin(points_[order_[i]]);
    hi = hi.cwiseMax(points_[order_[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return points_[a][axis] < points_[b][axis]; });
  const float split = points_[order_[mid]][axis];
  const int left = build(begin, mid, depth + 1);
  const int right = build(mid, end, depth + 1);
  nodes_[id].left = left;
  nodes_[id].right = right;
  nodes_[id].axis = axis;
  nodes_[id].split = split;
  return id;
}

std::pair<float, int> KdTree::nearest(const Vec3f& q, int exclude) const {
  auto r = nearestK(q, 1, exclude);
  return r.empty() ? std::pair<float, int>{0.f, -1} : r[0];
}

std::vector<std::pair<float, int>> KdTree::nearestK(const Vec3f& q, int k, int exclude) const {
  std::vector<std::pair<float, int>> best;
  if (nodes_.empty() || k <= 0) return best;
  best.reserve(k + 1);
  std::function<void(int)> visit = [&](int id) {
    const Node& n = nodes_[id];
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        const int p = order_[i];
        if (p == exclude) continue;
        std::pair<float, int> c{(points_[p] - q).squaredNorm(), p};
        if (int(best.size()) == k && !before(c, best.back())) continue;
        best.insert(std::upper_bound(best.begin(), best.end(), c, before), c);
        if (int(best.size()) > k) best.pop_back();
      }
      return;
    }
    const float delta = q[n.axis] - n.split;
    const int near_child = delta < 0.f ? n.left : n.right;
    const int far_child = delta < 0.f ? n.right : n.left;
    visit(near_child);
    if (int(best.size()) < k || delta * delta <= best.back().first) visit(far_child);
  };
  visit(0);
  return best;
}

void KdTree::forEachWithin(const Vec3f& q, float radius, const std::function<void(int)>& visit) const {
  if (nodes_.empty()) return;
  const float r2 = radius * radius;
  std::function<void(int)> walk = [&](int id) {
    const Node& n = nodes_[id];
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i)
        if ((points_[order_[i]] - q).squaredNorm() <= r2) visit(order_[i]);
      return;
    }
    const float delta = q[n.axis] - n.split;
    if (delta <= radius) walk(n.left);
    if (delta >= -radius) walk(n.right);
  };
  walk(0);
}

}  // namespace nvd::grid
