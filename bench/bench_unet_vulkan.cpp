// The Vulkan U-Net backend (engine/unet_vulkan.h) in nvd-bench:
// - registers the "vulkan" and "vulkan_direct" runners of `nvd-bench unet` (vulkan_patches_per_s,
//   ratio_vs_torch);
// - `nvd-bench unet-layers`: per-layer GPU times from timestamp queries, with GFLOP/s.
// Built only when nvd_engine_unet exists (bench/CMakeLists.txt defines the macro).
#ifdef NVD_BENCH_HAVE_VULKAN_UNET
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/bench_registry.h"
#include "bench/synthetic_patches.h"
#include "bench/unet_runners.h"
#include "core/error.h"
#include "engine/ops/conv3d_op.h"
#include "engine/ops/winograd_conv3d_op.h"
#include "engine/recorder.h"
#include "engine/unet_vulkan.h"
#include "net/folded.h"
#include "net/weights.h"

namespace nvd::bench {

namespace {

// The backend keeps a reference to its context; this owner keeps both alive together.
class OwningVulkanBackend : public net::UNetBackend {
 public:
  OwningVulkanBackend(const net::FoldedUNet& net, const gpu::ContextOptions& context_options,
                      const gpu::VulkanUNetOptions& options)
      : context_(gpu::Context::create(context_options)), backend_(net, *context_, options) {}
  std::string name() const override { return backend_.name(); }
  std::string device() const override { return backend_.device(); }
  const net::UNetArchitecture& architecture() const override { return backend_.architecture(); }
  int maxBatch() const override { return backend_.maxBatch(); }
  void forward(const float* patches, int count, float* logits) override { backend_.forward(patches, count, logits); }
  gpu::VulkanUNetBackend& backend() { return backend_; }

 private:
  std::unique_ptr<gpu::Context> context_;
  gpu::VulkanUNetBackend backend_;
};

std::unique_ptr<net::UNetBackend> makeVulkanRunner(const UNetRunnerContext& ctx, const gpu::VulkanUNetOptions& options,
                                                   std::string& why) {
  try {
    return std::make_unique<OwningVulkanBackend>(ctx.folded, gpu::ContextOptions{}, options);
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
}

// "vulkan": the backend's defaults. "vulkan_direct": every conv on the direct path (no
// Winograd), timed in the same run so that the two compare on the same machine load.
const UNetRunnerRegistrar vulkan_runner({"vulkan", [](const UNetRunnerContext& ctx, std::string& why) {
                                           return makeVulkanRunner(ctx, gpu::VulkanUNetOptions{}, why);
                                         }});
const UNetRunnerRegistrar vulkan_direct_runner({"vulkan_direct", [](const UNetRunnerContext& ctx, std::string& why) {
                                                  gpu::VulkanUNetOptions options;
                                                  options.winograd_min_edge = 0;
                                                  return makeVulkanRunner(ctx, options, why);
                                                }});

double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double loadAverage() {
  std::ifstream f("/proc/loadavg");
  double v = -1.0;
  f >> v;
  return v;
}

struct LayerBenchOptions {
  int width = 16;
  int depth = 4;
  int batch = 2;
  int repeats = 2;
  int voxels_per_lane = 0;
  int packs_per_lane = 0;
  gpu::VulkanUNetOptions defaults;  // the Winograd fields
  uint64_t seed = 1;
};

void runLayerBench(const LayerBenchOptions& o) {
  if (o.batch < 1 || o.repeats < 1) throw Error("unet-layers bench: --batch and --repeats must be >= 1");
  net::UNetArchitecture arch = net::paperArchitecture();
  arch.base_width = o.width;
  arch.depth = o.depth;
  const net::FoldedUNet folded = net::foldBatchNorm(net::randomUNetWeights(arch, o.seed));
  gpu::ContextOptions context_options;
  context_options.profiling = true;
  gpu::VulkanUNetOptions options;
  options.max_batch = o.batch;
  options.voxels_per_lane = o.voxels_per_lane;
  options.packs_per_lane = o.packs_per_lane;
  options.winograd_min_edge = o.defaults.winograd_min_edge;
  options.winograd_tiles_per_lane = o.defaults.winograd_tiles_per_lane;
  options.winograd_packs_per_lane = o.defaults.winograd_packs_per_lane;
  const auto build_start = std::chrono::steady_clock::now();
  OwningVulkanBackend owner(folded, context_options, options);
  const double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
  const std::vector<float> inputs = syntheticUdfPatches(o.batch);
  std::vector<float> logits(size_t(o.batch) * arch.output_channels * net::kPatchVoxels);
  owner.forward(inputs.data(), o.batch, logits.data());  // warm-up

  // Best of `repeats` per layer: the machine is shared, the minimum is the least disturbed.
  std::vector<gpu::UNetLayerProfile> best;
  double best_wall = 1e300, best_cpu = 1e300;
  for (int r = 0; r < o.repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_before = processCpuSeconds();
    owner.forward(inputs.data(), o.batch, logits.data());
    best_cpu = std::min(best_cpu, processCpuSeconds() - cpu_before);
    best_wall = std::min(best_wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const auto profile = owner.backend().layerProfile();
    if (best.empty()) best = profile;
    for (size_t i = 0; i < profile.size(); ++i) {
      if (profile[i].milliseconds < best[i].milliseconds) best[i] = profile[i];
    }
  }

  nlohmann::ordered_json out;
  out["bench"] = "unet-layers";
  out["device"] = owner.device();
  out["architecture"] = arch.describe();
  out["batch"] = o.batch;
  out["pipeline_build_seconds"] = build_seconds;
  out["wall_seconds_per_patch"] = best_wall / o.batch;
  // CPU seconds of the whole process (lavapipe's threads included) per patch: on a shared
  // machine this tracks the work better than wall time; / 2 estimates a quiet 2-core run.
  out["cpu_seconds_per_patch"] = best_cpu / o.batch;
  out["load_average_1m"] = loadAverage();
  double total_ms = 0.0, total_flop = 0.0;
  nlohmann::ordered_json layers = nlohmann::json::array();
  for (const auto& l : best) {
    const double flop = l.flop_per_patch * o.batch;
    total_ms += l.milliseconds;
    total_flop += flop;
    nlohmann::ordered_json j;
    j["layer"] = l.label;
    j["ms"] = l.milliseconds;
    j["gflop"] = flop * 1e-9;
    j["gflop_per_s"] = l.milliseconds > 0 && flop > 0 ? flop / (l.milliseconds * 1e6) : 0.0;
    if (!l.stage_milliseconds.empty()) j["stage_ms"] = l.stage_milliseconds;
    layers.push_back(j);
  }
  out["gpu_seconds_per_patch"] = total_ms * 1e-3 / o.batch;
  out["gflop_per_s"] = total_flop / (total_ms * 1e6);
  out["layers"] = layers;
  std::cout << out.dump(2) << std::endl;
}

const Registrar layer_bench([](CLI::App& app) {
  auto options = std::make_shared<LayerBenchOptions>();
  CLI::App* cmd = app.add_subcommand("unet-layers", "Vulkan U-Net: per-layer GPU time and GFLOP/s");
  cmd->add_option("--width", options->width, "base channel width")->capture_default_str();
  cmd->add_option("--depth", options->depth, "encoder levels")->capture_default_str();
  cmd->add_option("--batch", options->batch, "patches per submission")->capture_default_str();
  cmd->add_option("--repeats", options->repeats, "timed runs (best is kept)")->capture_default_str();
  cmd->add_option("--voxels-per-lane", options->voxels_per_lane, "conv tile along W (0 = default)");
  cmd->add_option("--packs-per-lane", options->packs_per_lane, "conv output packs per lane (0 = default)");
  cmd->add_option("--winograd-min-edge", options->defaults.winograd_min_edge,
                  "3x3x3 convs at edges >= this run as Winograd (0 = none)")
      ->capture_default_str();
  cmd->add_option("--winograd-tiles-per-lane", options->defaults.winograd_tiles_per_lane,
                  "Winograd GEMM tiles per lane (0 = default)");
  cmd->add_option("--winograd-packs-per-lane", options->defaults.winograd_packs_per_lane,
                  "Winograd GEMM output packs per lane (0 = default)");
  cmd->add_option("--seed", options->seed, "seed of the random weights")->capture_default_str();
  cmd->callback([options] { runLayerBench(*options); });
});

// One conv layer alone, for tuning the kernel: best-of-N GPU time from timestamps.
struct ConvBenchOptions {
  int in = 32, out = 32, edge = 32, kernel = 3, batch = 1, repeats = 3;
  int voxels_per_lane = 0, packs_per_lane = 0;
  bool upsampled = false;
  int skip = 0;  // channels of a second (concatenated) input
  bool winograd = false;
  int tiles_per_lane = 0;
};

void runConvBench(const ConvBenchOptions& o) {
  gpu::ContextOptions context_options;
  context_options.profiling = true;
  auto ctx = gpu::Context::create(context_options);
  net::ConvLayer layer;
  layer.name = "bench";
  layer.in_channels = o.in + o.skip;
  layer.out_channels = o.out;
  layer.kernel = o.kernel;
  layer.weight.assign(size_t(o.out) * layer.in_channels * o.kernel * o.kernel * o.kernel, 0.01f);
  layer.bias.assign(size_t(o.out), 0.f);
  gpu::ops::Conv3dSpec spec;
  spec.depth = spec.height = spec.width = o.edge;
  spec.a_channels = o.in;
  spec.b_channels = o.skip;
  spec.a_upsampled = o.upsampled;
  spec.activation = gpu::ops::Epilogue::ReLU;
  spec.voxels_per_lane = o.voxels_per_lane;
  spec.packs_per_lane = o.packs_per_lane;
  gpu::Arena weights(*ctx, gpu::MemoryClass::Weights), activations(*ctx, gpu::MemoryClass::Activations);
  const auto build_start = std::chrono::steady_clock::now();
  std::unique_ptr<gpu::ops::Conv3dOp> direct;
  std::unique_ptr<gpu::ops::WinogradConv3dOp> winograd;
  if (o.winograd)
    winograd = std::make_unique<gpu::ops::WinogradConv3dOp>(*ctx, weights, layer, spec, o.tiles_per_lane);
  else
    direct = std::make_unique<gpu::ops::Conv3dOp>(*ctx, weights, layer, spec);
  const double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();
  const gpu::ops::PackedShape a_shape = spec.aShape(), out_shape = spec.outputShape(o.out);
  gpu::ops::Conv3dIo io;
  const gpu::Buffer& a = activations.allocate(a_shape.bytesPerSample() * o.batch);
  const gpu::Buffer& out = activations.allocate(out_shape.bytesPerSample() * o.batch);
  io.a = a;
  if (o.skip) io.b = activations.allocate(spec.bShape().bytesPerSample() * o.batch);
  io.output = out;
  gpu::ops::WinogradScratch scratch;
  if (winograd)
    scratch = {activations.allocate(winograd->transformedBytes(uint32_t(o.batch))),
               activations.allocate(winograd->productBytes(uint32_t(o.batch)))};
  gpu::Recorder rec(*ctx);
  double best = 1e300, best_cpu = 1e300;
  std::map<std::string, double> best_stages;
  for (int r = 0; r < o.repeats + 1; ++r) {
    const double cpu_before = processCpuSeconds();
    rec.fill(a, 0x3c23d70a);  // 0.01f
    if (o.skip) rec.fill(*io.b.buffer, 0x3c23d70a);
    if (winograd)
      winograd->record(rec, io, scratch, uint32_t(o.batch), "conv");
    else
      direct->record(rec, io, uint32_t(o.batch), "conv");
    rec.submitAndWait();
    double ms = 0.0;
    std::map<std::string, double> stages;
    for (const auto& t : rec.timings()) {
      const gpu::StageLabel l = gpu::splitStageLabel(t.label);
      if (l.op != "conv") continue;
      ms += t.milliseconds;
      if (!l.stage.empty()) stages[l.stage] += t.milliseconds;
    }
    if (r > 0 && ms < best) {
      best = ms;
      best_stages = stages;
    }
    if (r > 0) best_cpu = std::min(best_cpu, processCpuSeconds() - cpu_before);
  }
  const double flop = 2.0 * layer.in_channels * o.out * std::pow(o.kernel, 3) * double(out_shape.voxels());
  nlohmann::ordered_json j;
  j["bench"] = "unet-conv";
  j["in"] = o.in;
  j["skip"] = o.skip;
  j["out"] = o.out;
  j["edge"] = o.edge;
  j["batch"] = o.batch;
  j["path"] = winograd ? "winograd" : "direct";
  if (winograd) {
    j["tiles_per_lane"] = winograd->tilesPerLane();
    j["packs_per_lane"] = winograd->packsPerLane();
    j["stage_ms"] = best_stages;
  } else {
    j["voxels_per_lane"] = direct->voxelsPerLane();
    j["packs_per_lane"] = direct->packsPerLane();
  }
  j["pipeline_build_seconds"] = build_seconds;
  j["ms"] = best;
  j["gflop_per_s"] = flop * o.batch / (best * 1e6);  // of the direct convolution on either path
  // On a shared machine wall time depends on the neighbours; CPU time much less so.
  j["cpu_seconds"] = best_cpu;
  j["gflop_per_cpu_s"] = flop * o.batch / (best_cpu * 1e9);
  std::cout << j.dump() << std::endl;
}

const Registrar conv_bench([](CLI::App& app) {
  auto o = std::make_shared<ConvBenchOptions>();
  CLI::App* cmd = app.add_subcommand("unet-conv", "Vulkan U-Net: one conv layer's GPU time and GFLOP/s");
  cmd->add_option("--in", o->in, "input channels (A)")->capture_default_str();
  cmd->add_option("--skip", o->skip, "channels of a concatenated second input")->capture_default_str();
  cmd->add_option("--out", o->out, "output channels")->capture_default_str();
  cmd->add_option("--edge", o->edge, "output edge")->capture_default_str();
  cmd->add_option("--kernel", o->kernel, "1 or 3")->capture_default_str();
  cmd->add_option("--batch", o->batch, "samples")->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "timed runs (best kept)")->capture_default_str();
  cmd->add_option("--voxels-per-lane", o->voxels_per_lane, "tile along W (0 = default)");
  cmd->add_option("--packs-per-lane", o->packs_per_lane, "output packs per lane (0 = default)");
  cmd->add_flag("--upsampled", o->upsampled, "input A at half resolution");
  cmd->add_flag("--winograd", o->winograd, "the Winograd F(4x4x4, 3x3x3) path instead of the direct conv");
  cmd->add_option("--tiles-per-lane", o->tiles_per_lane, "Winograd GEMM tiles per lane (0 = default)");
  cmd->callback([o] { runConvBench(*o); });
});

}  // namespace

}  // namespace nvd::bench
#endif
