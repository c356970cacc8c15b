#include "fit/grow_surfaces.h"

#include <algorithm>
#include <tuple>

#include "fit/projected_points.h"

namespace nvd::fit {

void growSurfaces(const UdfGrid& udf, const std::vector<Surface>& surfaces, std::vector<int32_t>& owner,
                  const std::vector<uint8_t>& claimable, const GrowthOptions& o) {
  const int R = udf.resolution;
  std::vector<size_t> frontier;
  for (size_t v = 0; v < owner.size(); ++v)
    if (owner[v] >= 0) {
      bool open = false;
      forEachNeighbour26(R, v, [&](size_t u) { open = open || (owner[u] < 0 && claimable[u]); });
      if (open) frontier.push_back(v);
    }
  struct Claim {
    size_t node;
    double distance;
    int32_t surface;
    bool operator<(const Claim& c) const { return std::tie(node, distance, surface) < std::tie(c.node, c.distance, c.surface); }
  };
  for (int layer = 0; layer < o.max_layers && !frontier.empty(); ++layer) {
    std::vector<Claim> claims;
    for (size_t v : frontier) {
      const Vec3d qv = projectedPoint(udf, v);
      const Surface& s = surfaces[owner[v]];
      forEachNeighbour26(R, v, [&](size_t u) {
        if (owner[u] >= 0 || !claimable[u]) return;
        const Vec3d qu = projectedPoint(udf, u);
        if ((qu - qv).norm() > o.max_step) return;
        const double d = surfaceDistance(s, qu);
        if (d <= o.accept) claims.push_back({u, d, owner[v]});
      });
    }
    std::sort(claims.begin(), claims.end());
    frontier.clear();
    for (size_t c = 0; c < claims.size(); ++c) {
      if (c > 0 && claims[c].node == claims[c - 1].node) continue;  // the closest surface wins
      owner[claims[c].node] = claims[c].surface;
      frontier.push_back(claims[c].node);
    }
  }
}

}  // namespace nvd::fit
