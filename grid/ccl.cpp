#include "grid/ccl.h"

#include <algorithm>

#include "core/error.h"
#include "grid/gpu_util.h"

namespace nvd::grid {

Components labelComponents(gpu::Context& ctx, const Grid3<uint8_t>& voxels) {
  if (voxels.resolution < 1 || voxels.channels != 1) throw Error("ccl: the voxel grid must have one channel and R >= 1");
  const uint64_t n = voxels.nodeCount();
  const uint64_t mask_bytes = (n + 3) / 4 * 4;
  gpu::Arena arena(ctx, gpu::MemoryClass::Activations);
  const gpu::Buffer& mask = arena.allocate(checkedBindingBytes(ctx, mask_bytes, 1, "ccl voxel mask"));
  checkTexelBinding(ctx, n, "ccl label grid");
  const gpu::Buffer& labels = arena.allocate(n * 4);
  const gpu::Buffer& ids = arena.allocate(n * 4);
  std::vector<uint8_t> padded(mask_bytes, 0);
  std::copy(voxels.data.begin(), voxels.data.end(), padded.begin());
  gpu::upload(ctx, mask, padded.data(), mask_bytes);

  struct Push {
    uint32_t voxels;
    int32_t resolution;
  } push{uint32_t(n), voxels.resolution};
  struct ChunkPush {
    uint32_t voxels, chunk, chunks;
  } chunk_push{uint32_t(n), scanChunkLength(n), 0};
  chunk_push.chunks = uint32_t((n + chunk_push.chunk - 1) / chunk_push.chunk);
  const gpu::Buffer& sums = arena.allocate(uint64_t(chunk_push.chunks + 1) * 4);

  gpu::Recorder rec(ctx);
  using gpu::Access;
  constexpr auto storage = GridBinding::Storage, uints = GridBinding::UintTexels, ints = GridBinding::IntTexels;
  dispatchLinear(rec, gridPipeline(ctx, "ccl_init", {kWorkgroupSize}, {storage, uints}, 4),
                 {{mask, Access::Read}, {labels, Access::Write}}, &push, 4, n, "ccl_init");
  dispatchLinear(rec, gridPipeline(ctx, "ccl_merge", {kWorkgroupSize}, {storage, uints}, sizeof push),
                 {{mask, Access::Read}, {labels, Access::ReadWrite}}, &push, sizeof push, n, "ccl_merge");
  dispatchLinear(rec, gridPipeline(ctx, "ccl_compress", {kWorkgroupSize}, {storage, uints}, 4),
                 {{mask, Access::Read}, {labels, Access::ReadWrite}}, &push, 4, n, "ccl_compress");
  dispatchLinear(rec, gridPipeline(ctx, "ccl_count_roots", {kWorkgroupSize}, {uints, storage}, sizeof chunk_push),
                 {{labels, Access::Read}, {sums, Access::Write}}, &chunk_push, sizeof chunk_push, chunk_push.chunks,
                 "ccl_count_roots");
  rec.dispatch(storagePipeline(ctx, "cells_scan_top", {}, 1, 4), {{sums, Access::ReadWrite}}, &chunk_push.chunks, 4, 1, 1,
               1, "scan_top");
  dispatchLinear(rec, gridPipeline(ctx, "ccl_number_roots", {kWorkgroupSize}, {uints, storage, ints}, sizeof chunk_push),
                 {{labels, Access::Read}, {sums, Access::Read}, {ids, Access::Write}}, &chunk_push, sizeof chunk_push,
                 chunk_push.chunks, "ccl_number_roots");
  dispatchLinear(rec, gridPipeline(ctx, "ccl_finalize", {kWorkgroupSize}, {uints, ints}, 4),
                 {{labels, Access::Read}, {ids, Access::ReadWrite}}, &push, 4, n, "ccl_finalize");
  submitAndReport(rec, ctx);

  Components c;
  c.labels = LabelGrid(voxels.resolution, 1);
  gpu::download(ctx, ids, c.labels.data.data(), n * 4);
  uint32_t count = 0;
  gpu::download(ctx, sums, &count, 4, uint64_t(chunk_push.chunks) * 4);
  c.count = int(count);
  return c;
}

}  // namespace nvd::grid
