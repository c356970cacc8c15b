#include "grid/gpu_util.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "core/error.h"

namespace nvd::grid {

const gpu::Pipeline& gridPipeline(gpu::Context& context, const std::string& shader, std::vector<uint32_t> spec,
                                  const std::vector<GridBinding>& bindings, uint32_t push_bytes) {
  gpu::PipelineDesc desc;
  desc.shader = shader;
  desc.spec = std::move(spec);
  for (const GridBinding b : bindings) {
    const bool texels = b != GridBinding::Storage;
    desc.bindings.push_back(texels ? VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    desc.texel_formats.push_back(b == GridBinding::UintTexels    ? VK_FORMAT_R32_UINT
                                 : b == GridBinding::IntTexels   ? VK_FORMAT_R32_SINT
                                 : b == GridBinding::FloatTexels ? VK_FORMAT_R32_SFLOAT
                                 : b == GridBinding::Vec4Texels  ? VK_FORMAT_R32G32B32A32_SFLOAT
                                                                 : VK_FORMAT_UNDEFINED);
  }
  desc.push_constant_bytes = push_bytes;
  return context.pipeline(desc);
}

const gpu::Pipeline& storagePipeline(gpu::Context& context, const std::string& shader, std::vector<uint32_t> spec,
                                     size_t bindings, uint32_t push_bytes) {
  return gridPipeline(context, shader, std::move(spec), std::vector<GridBinding>(bindings, GridBinding::Storage),
                      push_bytes);
}

void dispatchLinear(gpu::Recorder& recorder, const gpu::Pipeline& pipeline, const std::vector<gpu::Binding>& bindings,
                    const void* push, uint32_t push_bytes, uint64_t invocations, const char* label,
                    uint32_t workgroup_size) {
  const uint64_t groups = std::max<uint64_t>(1, (invocations + workgroup_size - 1) / workgroup_size);
  const uint64_t gx = std::min<uint64_t>(groups, 32768);
  const uint64_t gy = (groups + gx - 1) / gx;
  if (gy > 65535) throw Error(std::string("grid: dispatch '") + label + "' is too large for one submission");
  recorder.dispatch(pipeline, bindings, push, push_bytes, uint32_t(gx), uint32_t(gy), 1, label);
}

uint32_t scanChunkLength(uint64_t count) {
  return uint32_t(std::max<uint64_t>(256, (count + 32767) / 32768));
}

void recordExclusiveScan(gpu::Context& context, gpu::Recorder& recorder, gpu::Arena& scratch,
                         const gpu::BufferRange& values, const gpu::BufferRange& prefix, uint32_t count) {
  struct Push {
    uint32_t count, chunk, chunks;
  } push{count, scanChunkLength(count), 0};
  push.chunks = std::max<uint32_t>(1, (count + push.chunk - 1) / push.chunk);
  const gpu::Buffer& sums = scratch.allocate(uint64_t(push.chunks + 1) * 4);
  const auto& reduce = storagePipeline(context, "cells_scan_reduce", {kWorkgroupSize}, 2, sizeof(Push));
  const auto& top = storagePipeline(context, "cells_scan_top", {}, 1, 4);
  const auto& apply = storagePipeline(context, "cells_scan_apply", {kWorkgroupSize}, 3, sizeof(Push));
  dispatchLinear(recorder, reduce, {{values, gpu::Access::Read}, {sums, gpu::Access::Write}}, &push, sizeof push,
                 push.chunks, "scan_reduce");
  recorder.dispatch(top, {{sums, gpu::Access::ReadWrite}}, &push.chunks, 4, 1, 1, 1, "scan_top");
  dispatchLinear(recorder, apply, {{values, gpu::Access::Read}, {sums, gpu::Access::Read}, {prefix, gpu::Access::Write}},
                 &push, sizeof push, push.chunks, "scan_apply");
}

void submitAndReport(gpu::Recorder& recorder, const gpu::Context& context) {
  recorder.submitAndWait();
  static const bool report = std::getenv("NVD_GRID_PROFILE") != nullptr;
  if (!report || !context.profiling()) return;
  std::map<std::string, std::pair<double, int>> per_label;
  for (const auto& t : recorder.timings()) {
    auto& e = per_label[t.label];
    e.first += t.milliseconds;
    e.second += 1;
  }
  for (const auto& [label, e] : per_label) std::fprintf(stderr, "  %-22s %9.2f ms (%d)\n", label.c_str(), e.first, e.second);
}

uint64_t checkedBindingBytes(const gpu::Context& context, uint64_t n, uint64_t element_bytes, const std::string& what) {
  const uint64_t bytes = std::max<uint64_t>(4, n * element_bytes);
  if (bytes > context.info().max_storage_buffer_range)
    throw Error(what + " needs a " + std::to_string(bytes >> 20) + " MiB buffer binding, over this device's " +
                std::to_string(context.info().max_storage_buffer_range >> 20) + " MiB maxStorageBufferRange");
  return bytes;
}

void checkTexelBinding(const gpu::Context& context, uint64_t texels, const std::string& what) {
  if (texels > context.info().max_texel_buffer_elements)
    throw Error(what + " needs " + std::to_string(texels) + " texels, over this device's maxTexelBufferElements (" +
                std::to_string(context.info().max_texel_buffer_elements) + ")");
}

}  // namespace nvd::grid
