#include "fit/common_boundaries.h"

#include <algorithm>
#include <map>

#include "fit/projected_points.h"

namespace nvd::fit {

std::vector<CommonBoundary> commonBoundaries(const UdfGrid& udf, const std::vector<int32_t>& owner, double max_gap) {
  const int R = udf.resolution;
  std::map<std::pair<int, int>, CommonBoundary> pairs;
  for (size_t v = 0; v < owner.size(); ++v) {
    const int32_t a = owner[v];
    if (a < 0) continue;
    const int i = int(v / (size_t(R) * R)), j = int((v / R) % R), k = int(v % R);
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
  std::vector<CommonBoundary> out;
  for (auto& [key, cb] : pairs) out.push_back(std::move(cb));
  return out;
}

}  // namespace nvd::fit
