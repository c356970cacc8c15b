#include "fit/solid_occupancy.h"

#include <array>
#include <vector>

#include "core/error.h"

namespace nvd::fit {

Grid3<int8_t> solidOccupancy(const UdfGrid& udf, const OccupancyOptions& options) {
  const int R = udf.resolution;
  if (R < 2 || udf.channels < 1 || udf.data.size() != udf.nodeCount() * size_t(udf.channels))
    throw Error("solid occupancy: the UDF grid is empty or malformed (resolution " + std::to_string(R) + ")");
  const float far = float(options.far_voxels * gridSpacing(R));
  Grid3<int8_t> occ(R, 1, kUnknown);
  // Far nodes start as inside; a 6-neighbour flood fill from the far border nodes turns
  // their components outside.
  std::vector<size_t> stack;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        if (!(udf.at(i, j, k, 0) > far)) continue;
        const bool border = i == 0 || j == 0 || k == 0 || i == R - 1 || j == R - 1 || k == R - 1;
        occ.at(i, j, k) = border ? kOutside : kInside;
        if (border) stack.push_back(occ.node(i, j, k));
      }
  const size_t RR = size_t(R) * R;
  while (!stack.empty()) {
    const size_t n = stack.back();
    stack.pop_back();
    const int i = int(n / RR), j = int((n / R) % R), k = int(n % R);
    const std::array<std::array<int, 3>, 6> steps{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    for (const auto& s : steps) {
      const int a = i + s[0], b = j + s[1], c = k + s[2];
      if (a < 0 || b < 0 || c < 0 || a >= R || b >= R || c >= R) continue;
      int8_t& v = occ.at(a, b, c);
      if (v != kInside) continue;
      v = kOutside;
      stack.push_back(occ.node(a, b, c));
    }
  }
  return occ;
}

OccupancyCounts countOccupancy(const Grid3<int8_t>& occupancy) {
  OccupancyCounts c;
  for (size_t n = 0; n < occupancy.nodeCount(); ++n) {
    const int8_t v = occupancy.data[n * occupancy.channels];
    if (v > 0) ++c.inside;
    else if (v < 0) ++c.outside;
    else ++c.unknown;
  }
  return c;
}

}  // namespace nvd::fit
