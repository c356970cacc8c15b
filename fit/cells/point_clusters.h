#pragma once
// Single-linkage clusters of a subset of a point cloud: two points are in one cluster when a
// chain of subset points, each step at most `link` long, joins them. What the points off a
// model's faces are grouped by (fit/complete_model.h): one cluster per missing feature.
#include <cstddef>
#include <vector>

#include "core/geometry.h"

namespace nvd::fit {

struct PointCluster {
  std::vector<int> points;          // indices into the cloud, ascending
  Vec3d centre = Vec3d::Zero();     // their mean
};

// Clusters of the points whose `member` flag is set, at least `min_points` each, largest
// first (ties: the lowest first index). Deterministic.
std::vector<PointCluster> clusterPoints(const std::vector<Vec3f>& points, const std::vector<char>& member,
                                        double link, size_t min_points);

// The median distance from a point to its nearest neighbour, over an even subset of at most
// `samples` points: the cloud's sampling spacing. 0 for fewer than two points.
double medianPointSpacing(const std::vector<Vec3f>& points, size_t samples = 2000);

}  // namespace nvd::fit
