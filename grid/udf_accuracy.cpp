#include "grid/udf_accuracy.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace nvd::grid {

namespace {

double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

UdfErrorStats summarise(std::vector<double>& dist, std::vector<double>& angle) {
  UdfErrorStats s;
  s.nodes = dist.size();
  if (dist.empty()) return s;
  s.max_voxels = *std::max_element(dist.begin(), dist.end());
  s.median_voxels = quantile(dist, 0.5);
  s.p95_voxels = quantile(dist, 0.95);
  s.median_angle_degrees = quantile(angle, 0.5);
  s.p95_angle_degrees = quantile(angle, 0.95);
  return s;
}

}  // namespace

UdfAccuracy measureUdfAccuracy(const UdfGrid& udf, const AnalyticShape& shape, double band) {
  if (udf.channels != 4) throw Error("udf accuracy: the grid needs 4 channels (d, gx, gy, gz)");
  const int R = udf.resolution;
  const double voxel = gridSpacing(R);
  std::vector<double> dist[2], angle[2];
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const Vec3d x = udf.position(i, j, k);
        const Vec3d q = shape.closestPoint(x);
        const double d = (q - x).norm();
        const int which = d <= band ? 0 : 1;
        dist[which].push_back(std::abs(udf.at(i, j, k, 0) - d) / voxel);
        if (d > 1e-9) {
          const Vec3d g(udf.at(i, j, k, 1), udf.at(i, j, k, 2), udf.at(i, j, k, 3));
          const double c = g.dot(q - x) / (d * std::max(g.norm(), 1e-12));
          angle[which].push_back(std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846);
        }
      }
  return {summarise(dist[0], angle[0]), summarise(dist[1], angle[1])};
}

}  // namespace nvd::grid
