#include "fit/brep/depth_flood.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace nvd::fit {

uint16_t DepthFlood::levelOf(float d) const {
  return uint16_t(std::min(65535.0, 1.0 + std::floor(std::max(0.0, double(d)) / level)));
}

namespace {

// The flood walks a copy of the grid padded by one node on every side: the pad and the near
// nodes have level 0 (closed), so a step needs no bounds test, and the walk reads two bytes a
// node instead of the UDF's sixteen (the flood's order is far from the memory's).
struct PaddedLevels {
  int P = 0;  // padded resolution
  std::vector<uint16_t> level;
  size_t padded(size_t n, int R) const {
    const size_t RR = size_t(R) * R;
    return (size_t(n / RR + 1) * P + (n / R) % R + 1) * P + n % R + 1;
  }
};

PaddedLevels paddedLevels(const UdfGrid& udf, float far, const DepthFlood& flood) {
  const int R = udf.resolution;
  PaddedLevels g;
  g.P = R + 2;
  g.level.assign(size_t(g.P) * g.P * g.P, 0);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j) {
      uint16_t* row = &g.level[(size_t(i + 1) * g.P + j + 1) * g.P + 1];
      const float* d = &udf.data[udf.node(i, j, 0) * size_t(udf.channels)];
      for (int k = 0; k < R; ++k, d += udf.channels)
        if (*d > far) row[k] = flood.levelOf(*d);
    }
  return g;
}

}  // namespace

DepthFlood floodByDepth(const UdfGrid& udf, float far, const std::vector<std::pair<size_t, int8_t>>& seeds,
                        double level) {
  const int R = udf.resolution;
  if (!(level > 0) || udf.channels < 1 || udf.data.size() != udf.nodeCount() * size_t(udf.channels))
    throw Error("depth flood: the UDF grid is malformed or the level is not positive");
  DepthFlood flood;
  flood.level = level;
  const PaddedLevels g = paddedLevels(udf, far, flood);
  std::vector<uint16_t> pass(g.level.size(), 0);
  std::vector<int8_t> label(g.level.size(), 0);
  // One bucket per level: the flood pops the deepest nonempty one, so each node is reached
  // once, at its final pass (a pass can only fall as the flood descends).
  std::vector<std::vector<uint32_t>> buckets(65536);
  size_t deepest = 0;
  for (const auto& [n, l] : seeds) {
    if (n >= udf.nodeCount() || l == 0) continue;
    const size_t p = g.padded(n, R);
    if (g.level[p] == 0 || label[p] != 0) continue;
    pass[p] = g.level[p];
    label[p] = l;
    buckets[pass[p]].push_back(uint32_t(p));
    deepest = std::max<size_t>(deepest, pass[p]);
  }
  const std::array<ptrdiff_t, 6> steps{1, -1, g.P, -g.P, ptrdiff_t(g.P) * g.P, -ptrdiff_t(g.P) * g.P};
  for (size_t at = deepest; at >= 1; --at) {
    std::vector<uint32_t>& bucket = buckets[at];
    while (!bucket.empty()) {
      const size_t p = bucket.back();
      bucket.pop_back();
      for (const ptrdiff_t s : steps) {
        const size_t q = size_t(ptrdiff_t(p) + s);
        if (g.level[q] == 0 || label[q] != 0) continue;
        label[q] = label[p];
        pass[q] = std::min(uint16_t(at), g.level[q]);
        buckets[pass[q]].push_back(uint32_t(q));
      }
    }
    std::vector<uint32_t>().swap(bucket);
  }
  flood.pass.resize(udf.nodeCount());
  flood.label.resize(udf.nodeCount());
  for (size_t n = 0; n < udf.nodeCount(); ++n) {
    const size_t p = g.padded(n, R);
    flood.pass[n] = pass[p];
    flood.label[n] = label[p];
  }
  return flood;
}

}  // namespace nvd::fit
