#include "fit/cells/projected_points.h"

#include <cmath>
#include <unordered_set>

namespace nvd::fit {

FitPoints projectedPoints(const UdfGrid& udf, const std::vector<size_t>& nodes, double thin_cell,
                          std::vector<size_t>* kept) {
  FitPoints out;
  out.points.reserve(nodes.size());
  out.normals.reserve(nodes.size());
  if (kept) kept->clear();
  std::unordered_set<uint64_t> occupied;
  for (size_t node : nodes) {
    const Vec3d q = projectedPoint(udf, node);
    if (!q.allFinite()) continue;
    if (thin_cell > 0) {
      // 21 bits per axis covers [-1.5, 1.5] at cells down to 1.5e-6.
      uint64_t key = 0;
      for (int a = 0; a < 3; ++a) {
        const int64_t c = int64_t(std::floor((q[a] + 2.0) / thin_cell));
        key = (key << 21) | (uint64_t(c) & 0x1fffff);
      }
      if (!occupied.insert(key).second) continue;
    }
    out.points.push_back(q);
    out.normals.push_back(projectedNormal(udf, node));
    if (kept) kept->push_back(node);
  }
  return out;
}

}  // namespace nvd::fit
