#include "fit/cells/two_sided_share.h"

#include <cmath>
#include <unordered_map>

#include "fit/cells/projected_points.h"

namespace nvd::fit {

double twoSidedShare(const UdfGrid& udf, const std::vector<size_t>& nodes) {
  const double h = gridSpacing(udf.resolution);
  struct Bucket {
    Vec3d first;
    int count = 0;
    bool opposite = false;
  };
  std::unordered_map<uint64_t, Bucket> buckets;
  for (size_t v : nodes) {
    const float* f = &udf.data[4 * v];
    if (!(f[0] > h / 3)) continue;
    const Vec3d q = projectedPoint(udf, v);
    if (!q.allFinite()) continue;
    uint64_t key = 0;
    for (int a = 0; a < 3; ++a) key = (key << 21) | (uint64_t(int64_t(std::floor((q[a] + 2.0) / h))) & 0x1fffff);
    const Vec3d offset = -Vec3d(f[1], f[2], f[3]).normalized();  // node - foot, unit
    Bucket& b = buckets[key];
    if (b.count++ == 0)
      b.first = offset;
    else if (b.first.dot(offset) < -0.5)
      b.opposite = true;
  }
  int counted = 0, two_sided = 0;
  for (const auto& [key, b] : buckets) {
    if (b.count < 2) continue;
    ++counted;
    two_sided += b.opposite;
  }
  return counted ? double(two_sided) / double(counted) : 0.0;
}

}  // namespace nvd::fit
