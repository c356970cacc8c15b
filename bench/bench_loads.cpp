// nvd-bench loads: the cost of one per-lane vec4 access through each kind of descriptor, the
// number that decides how conv kernels read activations. On llvmpipe a storage-buffer access
// compiles to a per-lane loop with a bounds check per lane and component; a texel fetch goes
// through the (vectorised) texture path. Prints one JSON object: ns per lane-access per mode.
#include <chrono>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "bench/bench_registry.h"
#include "engine/context.h"
#include "engine/memory.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::bench {
namespace {

struct LoadsOptions {
  int lanes = 1 << 16;
  int accesses = 256;
  int elements = 1 << 16;  // vec4 in the source: 1 MiB, cache-resident like a conv's input slab
  int repeats = 3;
  int mode = -1;  // -1: all
};

void runLoadsBench(const LoadsOptions& o) {
  auto ctx = gpu::Context::create({});
  gpu::Arena arena(*ctx, gpu::MemoryClass::Activations);
  const VkDeviceSize bytes = VkDeviceSize(o.elements) * 16;
  const gpu::Buffer& source = arena.allocate(bytes);
  const gpu::Buffer& uniform = arena.allocate(65536);
  const gpu::Buffer& output = arena.allocate(bytes);
  std::vector<float> values(size_t(o.elements) * 4);
  for (size_t i = 0; i < values.size(); ++i) values[i] = float(i % 97) * 0.01f;
  gpu::upload(*ctx, source, values.data(), bytes);
  const char* names[] = {"ssbo_vec4_load", "texel_fetch_vec4", "image_load_vec4", "ssbo_float_load",
                         "ubo_vec4_dynamic_index", "ssbo_vec4_store", "image_store_vec4", "ubo_vec4_constant_index", "image_load_then_8_broadcasts",
                         "gemm_step_16_weights_ubo_constant", "gemm_step_16_weights_image_load", "gemm_step_16_no_loads"};
  auto timeOnce = [&](int mode, int accesses) {
    gpu::PipelineDesc desc;
    desc.shader = "bench_loads";
    desc.spec = {64, uint32_t(mode), uint32_t(accesses), uint32_t(o.elements)};
    desc.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                     VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
                     VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
    const gpu::Pipeline& pipeline = ctx->pipeline(desc);
    const bool image_written = mode == 6;
    double best = 1e30;
    for (int r = 0; r < o.repeats + 1; ++r) {
      gpu::Recorder rec(*ctx);
      rec.dispatch(pipeline,
                   {{source, gpu::Access::Read},
                    {source, gpu::Access::Read},
                    {source, gpu::Access::Read},
                    {output, image_written ? gpu::Access::ReadWrite : gpu::Access::Read},
                    {uniform, gpu::Access::Read},
                    {output, image_written ? gpu::Access::Read : gpu::Access::Write}},
                   nullptr, 0, uint32_t(o.lanes / 64));
      const auto t0 = std::chrono::steady_clock::now();
      rec.submitAndWait();
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (r > 0) best = std::min(best, s);  // the first run includes the JIT
    }
    return best;
  };
  nlohmann::json result = {{"bench", "loads"},
                           {"device", ctx->info().name},
                           {"subgroup_size", ctx->info().subgroup_size},
                           {"lanes", o.lanes},
                           {"accesses_per_lane", o.accesses}};
  for (int mode = 0; mode < int(std::size(names)); ++mode) {
    if (o.mode >= 0 && mode != o.mode) continue;
    const double empty = timeOnce(mode, 0), full = timeOnce(mode, o.accesses);
    result["ns_per_lane_access"][names[mode]] = (full - empty) * 1e9 / (double(o.lanes) * o.accesses);
  }
  std::cout << result.dump(2) << std::endl;
}

Registrar registrar([](CLI::App& app) {
  auto o = std::make_shared<LoadsOptions>();
  auto* cmd = app.add_subcommand("loads", "Vulkan: ns per per-lane vec4 access by descriptor kind (SSBO, texel, image, UBO)");
  cmd->add_option("--lanes", o->lanes, "invocations (multiple of 64)");
  cmd->add_option("--accesses", o->accesses, "accesses per lane");
  cmd->add_option("--repeats", o->repeats, "timed runs (best is kept)");
  cmd->add_option("--elements", o->elements, "vec4 in the source and output, a power of two (default 1 MiB)");
  cmd->add_option("--mode", o->mode, "only this access kind (index into the list; -1 all)");
  cmd->callback([o] { runLoadsBench(*o); });
});

}  // namespace
}  // namespace nvd::bench
