#include "fit/cells/point_clusters.h"

#include <algorithm>
#include <cmath>

#include "core/kd_tree.h"

namespace nvd::fit {

std::vector<PointCluster> clusterPoints(const std::vector<Vec3f>& points, const std::vector<char>& member,
                                        double link, size_t min_points) {
  std::vector<int> subset;
  std::vector<Vec3f> subset_points;
  for (size_t i = 0; i < points.size() && i < member.size(); ++i)
    if (member[i]) {
      subset.push_back(int(i));
      subset_points.push_back(points[i]);
    }
  std::vector<PointCluster> clusters;
  if (subset.empty()) return clusters;
  const KdTree tree(subset_points);
  std::vector<char> seen(subset.size(), 0);
  for (size_t first = 0; first < subset.size(); ++first) {
    if (seen[first]) continue;
    std::vector<int> stack{int(first)}, found;
    seen[first] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      found.push_back(i);
      tree.forEachWithin(subset_points[i], float(link), [&](int j) {
        if (!seen[j]) seen[j] = 1, stack.push_back(j);
      });
    }
    if (found.size() < min_points) continue;
    PointCluster c;
    for (int i : found) {
      c.points.push_back(subset[i]);
      c.centre += subset_points[i].cast<double>();
    }
    std::sort(c.points.begin(), c.points.end());
    c.centre /= double(found.size());
    clusters.push_back(std::move(c));
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const PointCluster& a, const PointCluster& b) { return a.points.size() > b.points.size(); });
  return clusters;
}

double medianPointSpacing(const std::vector<Vec3f>& points, size_t samples) {
  if (points.size() < 2) return 0;
  const KdTree tree(points);
  const size_t n = std::min(samples, points.size());
  std::vector<float> nearest;
  nearest.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const int i = int(k * points.size() / n);
    nearest.push_back(tree.nearest(points[i], i).first);
  }
  std::nth_element(nearest.begin(), nearest.begin() + n / 2, nearest.end());
  return std::sqrt(double(nearest[n / 2]));
}

}  // namespace nvd::fit
