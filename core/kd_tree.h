#pragma once
// A static 3-D kd-tree over float points: nearest point, k nearest, all within a radius
// (float squared distances, ties broken by point index so queries are deterministic), and
// the metrics' exact nearest distances in double (nearestDistance, mean nearest distance
// between two trees and a cheap lower bound of it).
//
// Points are copied and reordered so that every node owns a contiguous range; queries that
// return indices return the index into the constructor's vector. Each node keeps the tight
// bounding box of its points, and a subtree is skipped when that box is farther than the
// best distance found so far; with tight boxes a query far from a sampled patch still
// visits only the few leaves near its foot point, which is what keeps the metrics' pair
// costs of a 100k-point shape fast.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace nvd {

class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(const std::vector<Vec3f>& points);

  bool empty() const { return points_.empty(); }
  size_t size() const { return points_.size(); }

  // (squared distance, index) of the nearest point, skipping index `exclude` (-1: none);
  // (0, -1) when no point is left.
  std::pair<float, int> nearest(const Vec3f& q, int exclude = -1) const;
  // The k nearest (ascending by squared distance, then index), skipping `exclude`.
  std::vector<std::pair<float, int>> nearestK(const Vec3f& q, int k, int exclude = -1) const;
  // Calls visit(index) for every point with |p - q| <= radius, in no particular order.
  void forEachWithin(const Vec3f& q, float radius, const std::function<void(int)>& visit) const;

  // Euclidean distance (in double) from `query` to the nearest point; +inf for an empty tree.
  double nearestDistance(const Vec3f& query) const;

  // Mean nearest distance from every point of `from` to this tree. The queries are made in
  // the spatial order of `from`'s tree, each starting from the distance to the previous
  // query's nearest point: an exact upper bound that prunes most of the descent.
  double meanNearestDistanceFrom(const KdTree& from) const;

  // A cheap lower bound on meanNearestDistanceFrom(from): every point of a leaf of `from`
  // is at least as far from this tree's points as the leaf box is from the nearest of this
  // tree's depth-2 boxes (which cover all its points). O(leaves of from).
  double meanDistanceLowerBoundFrom(const KdTree& from) const;

  // The stored points, in the tree's (spatially coherent) order; orderedPoints()[i] is the
  // constructor's point originalIndex(i).
  const std::vector<Vec3f>& orderedPoints() const { return points_; }
  int originalIndex(size_t ordered) const { return original_index_[ordered]; }

 private:
  struct Node {
    float box_min[3];
    float box_max[3];
    uint32_t begin = 0, end = 0;    // range in points_
    int32_t left = -1, right = -1;  // children; -1 on leaves
  };
  static constexpr uint32_t kLeafSize = 12;

  int32_t build(uint32_t begin, uint32_t end, const std::vector<Vec3f>& input);
  void collectCover(int32_t node, int depth, std::vector<int32_t>& cover) const;
  void searchDistance(int32_t node, const double query[3], double& best_squared, uint32_t& best_ordered) const;
  void searchK(int32_t node, const Vec3f& q, size_t k, int exclude, std::vector<std::pair<float, int>>& best) const;
  void searchWithin(int32_t node, const Vec3f& q, float radius_squared, const std::function<void(int)>& visit) const;

  std::vector<Vec3f> points_;        // reordered so that every node owns a contiguous range
  std::vector<int> original_index_;  // points_[i] is input point original_index_[i]
  std::vector<Node> nodes_;
};

}  // namespace nvd
