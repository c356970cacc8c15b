#include "fit/cells/grow_surfaces.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <tuple>

#include "fit/cells/projected_points.h"

namespace nvd::fit {

namespace {

// Runs fn(begin, end, out) over `count` items in fixed chunks, each with its own output, and
// concatenates the outputs in chunk order: the result does not depend on the thread count.
template <typename T, typename Fn>
std::vector<T> collectInChunks(size_t count, Fn&& fn) {
  constexpr size_t kChunk = 4096;
  const size_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<std::vector<T>> parts(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    fn(c * kChunk, std::min(count, (c + 1) * kChunk), parts[c]);
  });
  size_t total = 0;
  for (const auto& p : parts) total += p.size();
  std::vector<T> all;
  all.reserve(total);
  for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

struct Claim {
  size_t node;
  double distance;
  int32_t surface;
  bool operator<(const Claim& c) const { return std::tie(node, distance, surface) < std::tie(c.node, c.distance, c.surface); }
};

}  // namespace

void growSurfaces(const UdfGrid& udf, const std::vector<Surface>& surfaces, std::vector<int32_t>& owner,
                  const std::vector<uint8_t>& claimable, const GrowthOptions& o) {
  const int R = udf.resolution;
  auto open = [&](size_t u) { return owner[u] < 0 && claimable[u]; };
  std::vector<size_t> frontier = collectInChunks<size_t>(owner.size(), [&](size_t begin, size_t end, auto& out) {
    for (size_t v = begin; v < end; ++v) {
      if (owner[v] < 0) continue;
      bool any = false;
      forEachNeighbour26(R, v, [&](size_t u) { any = any || open(u); });
      if (any) out.push_back(v);
    }
  });
  for (int layer = 0; layer < o.max_layers && !frontier.empty(); ++layer) {
    // Every claim of the layer is made against the owners before it, so the claims are
    // independent of each other and of their order; the sort makes the result exact.
    std::vector<Claim> claims = collectInChunks<Claim>(frontier.size(), [&](size_t begin, size_t end, auto& out) {
      for (size_t f = begin; f < end; ++f) {
        const size_t v = frontier[f];
        const Vec3d qv = projectedPoint(udf, v);
        const Surface& s = surfaces[owner[v]];
        forEachNeighbour26(R, v, [&](size_t u) {
          if (!open(u)) return;
          const Vec3d qu = projectedPoint(udf, u);
          if ((qu - qv).norm() > o.max_step) return;
          const double d = surfaceDistance(s, qu);
          if (d <= o.accept) out.push_back({u, d, owner[v]});
        });
      }
    });
    tbb::parallel_sort(claims.begin(), claims.end());
    frontier.clear();
    for (size_t c = 0; c < claims.size(); ++c) {
      if (c > 0 && claims[c].node == claims[c - 1].node) continue;  // the closest surface wins
      owner[claims[c].node] = claims[c].surface;
      frontier.push_back(claims[c].node);
    }
  }
}

}  // namespace nvd::fit
