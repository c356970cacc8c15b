// CPU reference of fillHolesAlongRays: the same walk as shaders/cells_fill_holes.comp, on
// the same octahedral-quantised directions, so the two agree voxel for voxel up to
// float rounding at exact .5 positions.
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <string>

#include "core/error.h"
#include "grid/hole_filling.h"
#include "grid/octahedral.h"

namespace nvd::grid {

BoundaryMask fillHolesAlongRaysReference(const UdfGrid& udf, const BoundaryMask& boundary, const HoleFillingOptions& o) {
  if (udf.channels != 4 || boundary.resolution != udf.resolution)
    throw Error("hole filling: the UDF (4 channels) and the boundary mask must have the same resolution");
  const int R = udf.resolution;
  const uint64_t voxels = udf.nodeCount();
  const float voxel = float(gridSpacing(R)), max_change = o.max_change_voxels * voxel;
  std::vector<Vec3f> dir(voxels);
  tbb::parallel_for(uint64_t(0), voxels, [&](uint64_t v) {
    dir[v] = decodeOctahedral(encodeOctahedral(Vec3f(udf.data[4 * v + 1], udf.data[4 * v + 2], udf.data[4 * v + 3])));
  });
  std::vector<std::atomic<uint8_t>> out(voxels);
  for (uint64_t v = 0; v < voxels; ++v) out[v].store(boundary.data[v], std::memory_order_relaxed);
  tbb::parallel_for(0, R, [&](int i) {
    std::vector<uint64_t> visited;
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const uint64_t v = udf.node(i, j, k);
        const float dv = udf.data[4 * v];
        if (!(dv <= o.band)) continue;
        const Vec3f n = dir[v];
        visited.clear();
        uint32_t votes = boundary.data[v] ? 1 : 0;
        for (int s = -1; s <= 1; s += 2) {
          float sign = 1.f;
          bool crossed = false;
          float prev = dv;
          Eigen::Vector3i last(i, j, k);
          for (int t = 1; t <= o.max_steps; ++t) {
            const Vec3f pos = Vec3f(float(i), float(j), float(k)) + (float(t) * float(s)) * n;
            const Eigen::Vector3i u(int(std::floor(pos.x() + 0.5f)), int(std::floor(pos.y() + 0.5f)),
                                    int(std::floor(pos.z() + 0.5f)));
            if (u.minCoeff() < 0 || u.maxCoeff() >= R) break;
            if (u == last) continue;
            last = u;
            const uint64_t ui = udf.node(u.x(), u.y(), u.z());
            const float du = udf.data[4 * ui];
            if (!(du <= o.band) || std::abs(du - prev) > max_change) break;
            const float c = n.dot(dir[ui]);
            if (sign * c < o.direction_cos) {
              if (crossed || !(c < o.crossing_cos && du < voxel)) break;
              crossed = true;
              sign = -1.f;
            }
            prev = du;
            visited.push_back(ui);
            if (boundary.data[ui]) ++votes;
          }
        }
        if (2 * votes <= visited.size() + 1) continue;
        out[v].store(1, std::memory_order_relaxed);
        for (uint64_t u : visited) out[u].store(1, std::memory_order_relaxed);
      }
  });
  BoundaryMask result(R, 1);
  for (uint64_t v = 0; v < voxels; ++v) result.data[v] = out[v].load(std::memory_order_relaxed);
  return result;
}

}  // namespace nvd::grid
