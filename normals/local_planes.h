#pragma once
// The least-squares plane of each point's neighbourhood (the point and its k nearest
// neighbours): centroid c, unit normal m (the covariance's smallest eigenvector, sign
// arbitrary) and rms = sqrt(lambda_min), the RMS distance of the neighbourhood to its plane.
// On a smooth patch rms is the curvature's sagitta plus the noise; across a sharp edge it is
// a large fraction of the neighbourhood's radius, which is what lets estimate_normals pick a
// neighbourhood that stays on one side.
#include <vector>

#include "core/geometry.h"
#include "core/kd_tree.h"

namespace nvd::normals {

struct LocalPlane {
  Vec3d centroid = Vec3d::Zero();
  Vec3d normal = Vec3d::UnitZ();
  double rms = 0;     // RMS distance of the neighbourhood to the plane
  double radius = 0;  // distance from the centroid to the farthest member
};

// Each point's k nearest neighbours (itself excluded), ascending by distance.
std::vector<std::vector<int>> nearestNeighbours(const KdTree& tree, const std::vector<Vec3f>& points, int k);

// PCA plane of the points `members` of `points`.
LocalPlane fitLocalPlane(const std::vector<Vec3f>& points, const std::vector<int>& members);

// One plane per point, over the point and its first k entries of `neighbours`.
std::vector<LocalPlane> localPlanes(const std::vector<Vec3f>& points, const std::vector<std::vector<int>>& neighbours,
                                    int k);

}  // namespace nvd::normals
