#include "normals/local_planes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace nvd::normals {

std::vector<std::vector<int>> nearestNeighbours(const KdTree& tree, const std::vector<Vec3f>& points, int k) {
  std::vector<std::vector<int>> out(points.size());
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    const auto found = tree.nearestK(points[i], k, int(i));
    out[i].reserve(found.size());
    for (const auto& [d2, j] : found) out[i].push_back(j);
  });
  return out;
}

LocalPlane fitLocalPlane(const std::vector<Vec3f>& points, const std::vector<int>& members) {
  LocalPlane plane;
  if (members.empty()) return plane;
  for (int m : members) plane.centroid += points[m].cast<double>();
  plane.centroid /= double(members.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int m : members) {
    const Vec3d d = points[m].cast<double>() - plane.centroid;
    covariance += d * d.transpose();
    plane.radius = std::max(plane.radius, d.norm());
  }
  covariance /= double(members.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  plane.normal = eigen.eigenvectors().col(0).normalized();
  plane.rms = std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));
  return plane;
}

std::vector<LocalPlane> localPlanes(const std::vector<Vec3f>& points, const std::vector<std::vector<int>>& neighbours,
                                    int k) {
  std::vector<LocalPlane> planes(points.size());
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    std::vector<int> members{int(i)};
    const size_t n = std::min(neighbours[i].size(), size_t(k));
    members.insert(members.end(), neighbours[i].begin(), neighbours[i].begin() + n);
    planes[i] = fitLocalPlane(points, members);
  });
  return planes;
}

}  // namespace nvd::normals
