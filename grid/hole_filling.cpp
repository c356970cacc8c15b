#include "grid/hole_filling.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>

#include "core/error.h"
#include "grid/gpu_util.h"
#include "grid/octahedral.h"

namespace nvd::grid {

namespace {

void checkPair(const UdfGrid& udf, const BoundaryMask& boundary, const char* what) {
  if (udf.channels != 4) throw Error(std::string(what) + ": the UDF grid needs 4 channels (d, gx, gy, gz)");
  if (boundary.resolution != udf.resolution || boundary.channels != 1)
    throw Error(std::string(what) + ": boundary mask resolution " + std::to_string(boundary.resolution) +
                " does not match the UDF resolution " + std::to_string(udf.resolution));
}

}  // namespace

BoundaryMask markBandAndBorder(const UdfGrid& udf, const BoundaryMask& boundary, float band, int border) {
  checkPair(udf, boundary, "cells");
  const int R = udf.resolution;
  BoundaryMask out = boundary;
  tbb::parallel_for(0, R, [&](int i) {
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const bool edge = std::min({i, j, k}) < border || std::max({i, j, k}) >= R - border;
        uint8_t& m = out.at(i, j, k);
        m = (m != 0 || edge || !(udf.at(i, j, k, 0) <= band)) ? 1 : 0;
      }
  });
  return out;
}

BoundaryMask fillHolesAlongRays(gpu::Context& ctx, const UdfGrid& udf, const BoundaryMask& boundary,
                                const HoleFillingOptions& o) {
  checkPair(udf, boundary, "hole filling");
  if (o.max_steps != 32) throw Error("hole filling: the GPU pass is compiled for max_steps = 32");
  const uint64_t voxels = udf.nodeCount();
  gpu::Arena arena(ctx, gpu::MemoryClass::Activations);
  const uint64_t mask_bytes = (voxels + 3) / 4 * 4;
  checkTexelBinding(ctx, voxels, "hole filling distance grid");
  const gpu::Buffer& d_buf = arena.allocate(voxels * 4);
  const gpu::Buffer& g_buf = arena.allocate(voxels * 4);
  const gpu::Buffer& in_buf = arena.allocate(checkedBindingBytes(ctx, mask_bytes, 1, "hole filling mask"));
  const gpu::Buffer& out_buf = arena.allocate(mask_bytes);
  // Straight into mapped memory where the device allows it (lavapipe does); directions only
  // for band voxels, the only ones a ray visits.
  std::vector<float> dist_staging;
  std::vector<uint32_t> dir_staging;
  float* dist = d_buf.mapped ? reinterpret_cast<float*>(d_buf.mapped) : (dist_staging.resize(voxels), dist_staging.data());
  uint32_t* dir = g_buf.mapped ? reinterpret_cast<uint32_t*>(g_buf.mapped) : (dir_staging.resize(voxels), dir_staging.data());
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, voxels, 1 << 16), [&](const tbb::blocked_range<uint64_t>& r) {
    for (uint64_t v = r.begin(); v < r.end(); ++v) {
      const float d = udf.data[4 * v];
      dist[v] = d;
      dir[v] = d <= o.band ? encodeOctahedral(Vec3f(udf.data[4 * v + 1], udf.data[4 * v + 2], udf.data[4 * v + 3])) : 0u;
    }
  });
  if (!d_buf.mapped) gpu::upload(ctx, d_buf, dist, voxels * 4);
  if (!g_buf.mapped) gpu::upload(ctx, g_buf, dir, voxels * 4);
  std::vector<uint8_t> padded(mask_bytes, 0);
  std::transform(boundary.data.begin(), boundary.data.end(), padded.begin(), [](uint8_t m) { return uint8_t(m != 0); });
  gpu::upload(ctx, in_buf, padded.data(), mask_bytes);
  struct Push {
    uint32_t voxels;
    int32_t resolution;
    float band, voxel, direction_cos, crossing_cos, max_change;
  } push{uint32_t(voxels), udf.resolution, o.band, float(gridSpacing(udf.resolution)), o.direction_cos, o.crossing_cos,
         o.max_change_voxels * float(gridSpacing(udf.resolution))};
  gpu::Recorder rec(ctx);
  rec.copy(in_buf, out_buf, mask_bytes);
  const auto storage = GridBinding::Storage;
  dispatchLinear(rec,
                 gridPipeline(ctx, "cells_fill_holes", {kWorkgroupSize, 32u},
                              {GridBinding::FloatTexels, GridBinding::UintTexels, storage, storage}, sizeof push),
                 {{d_buf, gpu::Access::Read}, {g_buf, gpu::Access::Read}, {in_buf, gpu::Access::Read},
                  {out_buf, gpu::Access::ReadWrite}},
                 &push, sizeof push, voxels, "cells_fill_holes");
  submitAndReport(rec, ctx);
  gpu::download(ctx, out_buf, padded.data(), mask_bytes);
  BoundaryMask out(udf.resolution, 1);
  std::copy(padded.begin(), padded.begin() + voxels, out.data.begin());
  return out;
}

}  // namespace nvd::grid
