#pragma once
// Exact nearest-neighbour distances in 3D for the metrics. Points are stored as float (what
// the PLY files hold, as in the reference's float32 nanoflann trees) and distances are
// computed in double. Each node keeps the tight bounding box of its points, and a subtree is
// skipped when that box is farther than the best distance found so far; with tight boxes a
// query far from a sampled patch still visits only the few leaves near its foot point, which
// is what keeps the primitive pair costs of a 100k-point shape fast.
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace nvd::eval {

class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(const std::vector<Vec3f>& points);

  bool empty() const { return points_.empty(); }
  size_t size() const { return points_.size(); }

  // Euclidean distance from `query` to the nearest stored point; +inf for an empty tree.
  double nearestDistance(const Vec3f& query) const;

  // Mean nearest distance from every point of `from` to this tree. The queries are made in
  // the spatial order of `from`'s tree, each starting from the distance to the previous
  // query's nearest point: an exact upper bound that prunes most of the descent.
  double meanNearestDistanceFrom(const KdTree& from) const;

  // A cheap lower bound on meanNearestDistanceFrom(from): every point of a leaf of `from`
  // is at least as far from this tree's points as the leaf box is from the nearest of this
  // tree's depth-2 boxes (which cover all its points). O(leaves of from).
  double meanDistanceLowerBoundFrom(const KdTree& from) const;

  // The stored points, in the tree's (spatially coherent) order.
  const std::vector<Vec3f>& orderedPoints() const { return points_; }

 private:
  struct Node {
    float box_min[3];
    float box_max[3];
    uint32_t begin = 0, end = 0;        // range in points_ (leaves only)
    int32_t left = -1, right = -1;      // children; -1 on leaves
  };
  static constexpr uint32_t kLeafSize = 12;

  int32_t build(uint32_t begin, uint32_t end);
  void collectCover(int32_t node, int depth, std::vector<int32_t>& cover) const;
  void search(int32_t node, const double query[3], double& best_squared, uint32_t& best_index) const;

  std::vector<Vec3f> points_;  // reordered so that every node owns a contiguous range
  std::vector<Node> nodes_;
};

}  // namespace nvd::eval
