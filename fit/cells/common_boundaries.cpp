#include "fit/cells/common_boundaries.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>

#include "fit/cells/projected_points.h"

namespace nvd::fit {

std::vector<CommonBoundary> commonBoundaries(const UdfGrid& udf, const std::vector<int32_t>& owner, double max_gap) {
  const int R = udf.resolution;
  using PairMap = std::map<std::pair<int, int>, CommonBoundary>;
  // One map per x slab, merged in slab order: each pair's points keep the order of a single
  // pass over the nodes.
  std::vector<PairMap> slabs(R);
  tbb::parallel_for(0, R, [&](int i) {
    PairMap& pairs = slabs[i];
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const size_t v = (size_t(i) * R + j) * R + k;
        const int32_t a = owner[v];
        if (a < 0) continue;
        // The 13 "forward" neighbours visit every unordered pair once.
        for (int dx = 0; dx <= 1; ++dx)
          for (int dy = (dx ? -1 : 0); dy <= 1; ++dy)
            for (int dz = (dx || dy ? -1 : 1); dz <= 1; ++dz) {
              const int x = i + dx, y = j + dy, z = k + dz;
              if (y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
              const size_t u = (size_t(x) * R + y) * R + z;
              const int32_t b = owner[u];
              if (b < 0 || b == a) continue;
              const Vec3d qv = projectedPoint(udf, v), qu = projectedPoint(udf, u);
              if ((qv - qu).norm() > max_gap) continue;
              auto& cb = pairs[{std::min(a, b), std::max(a, b)}];
              cb.a = std::min(a, b);
              cb.b = std::max(a, b);
              ++cb.contacts;
              cb.points.push_back(0.5 * (qv + qu));
            }
      }
  });
  PairMap pairs;
  for (auto& slab : slabs)
    for (auto& [key, cb] : slab) {
      auto& all = pairs[key];
      all.a = cb.a;
      all.b = cb.b;
      all.contacts += cb.contacts;
      all.points.insert(all.points.end(), cb.points.begin(), cb.points.end());
    }
  std::vector<CommonBoundary> out;
  for (auto& [key, cb] : pairs) out.push_back(std::move(cb));
  return out;
}

}  // namespace nvd::fit
