// nvd-bench unet-grid: the whole boundary-prediction stage (net/inference.h) on a synthetic
// R^3 UDF grid with one backend (cpu-ref or any registered runner: torch, vulkan): patches
// total/run/skipped by the band test, network time vs driver overhead, boundary count.
#include <tbb/global_control.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/bench_registry.h"
#include "bench/synthetic_patches.h"
#include "bench/unet_runners.h"
#include "core/error.h"
#include "net/backend.h"
#include "net/folded.h"
#include "net/inference.h"
#include "net/weights.h"

namespace nvd::bench {

namespace {

struct UNetGridBenchOptions {
  bool json = false;  // always JSON
  int resolution = 64;
  int width = 16;
  std::string backend = "cpu-ref";
  bool no_tta = false;
  int batch = 16;
  float band = 0.07f;
  int threads = 0;
  uint64_t seed = 1;
  std::string weights_path;
};

void runUNetGridBench(const UNetGridBenchOptions& o) {
  std::unique_ptr<tbb::global_control> thread_limit;
  if (o.threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  const int threads = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  net::UNetArchitecture arch = net::paperArchitecture();
  arch.base_width = o.width;
  const net::UNetWeights weights =
      o.weights_path.empty() ? net::randomUNetWeights(arch, o.seed) : net::readUNetWeights(o.weights_path, arch);
  const net::FoldedUNet folded = net::foldBatchNorm(weights);

  std::unique_ptr<net::UNetBackend> backend;
  if (o.backend == "cpu-ref") {
    backend = std::make_unique<net::CpuReferenceBackend>(folded);
  } else {
    auto it = std::find_if(unetRunnerRegistry().begin(), unetRunnerRegistry().end(),
                           [&](const UNetRunner& r) { return r.key == o.backend; });
    if (it == unetRunnerRegistry().end())
      throw Error("unet-grid bench: backend '" + o.backend + "' is not built into this nvd-bench");
    std::string why;
    backend = it->create(UNetRunnerContext{weights, folded, threads}, why);
    if (!backend) throw Error("unet-grid bench: backend '" + o.backend + "' unavailable: " + why);
  }

  const UdfGrid udf = syntheticUdfGrid(o.resolution);
  net::InferenceOptions options;
  options.batch_size = o.batch;
  options.flip_tta = !o.no_tta;
  options.band = o.band;
  const net::InferenceResult result = net::predictBoundary(udf, *backend, options);
  const net::InferenceStats& s = result.stats;

  nlohmann::ordered_json out;
  out["bench"] = "unet-grid";
  out["backend"] = backend->name();
  out["device"] = backend->device();
  out["threads"] = threads;
  out["architecture"] = arch.describe();
  out["weights"] = o.weights_path.empty() ? "random seed " + std::to_string(o.seed) : o.weights_path;
  out["resolution"] = o.resolution;
  out["flip_tta"] = options.flip_tta;
  out["batch"] = o.batch;
  out["band"] = o.band;
  out["patches_total"] = s.patches_total;
  out["patches_run"] = s.patches_run;
  out["patches_skipped"] = s.patches_skipped;
  out["network_patch_evaluations"] = s.network_patch_evaluations;
  out["boundary_voxels"] = s.boundary_voxels;
  out["seconds_total"] = s.seconds_total;
  out["seconds_network"] = s.seconds_network;
  out["seconds_driver_overhead"] = s.seconds_total - s.seconds_network;
  out["network_patches_per_s"] = s.seconds_network > 0 ? s.network_patch_evaluations / s.seconds_network : 0.0;
  std::cout << out.dump(2) << std::endl;
}

const Registrar unet_grid_bench([](CLI::App& app) {
  auto options = std::make_shared<UNetGridBenchOptions>();
  CLI::App* cmd = app.add_subcommand("unet-grid", "whole-grid boundary inference (tiling, band skip, TTA) with one backend");
  cmd->add_flag("--json", options->json, "print JSON (always on)");
  cmd->add_option("--resolution", options->resolution, "grid resolution R (multiple of 16)")->capture_default_str();
  cmd->add_option("--width", options->width, "base channel width")->capture_default_str();
  cmd->add_option("--backend", options->backend, "cpu-ref, or a registered runner (torch, vulkan)")->capture_default_str();
  cmd->add_flag("--no-tta", options->no_tta, "one pass instead of the 4-pass flip TTA");
  cmd->add_option("--batch", options->batch, "patches per backend call")->capture_default_str();
  cmd->add_option("--band", options->band, "skip patches whose centre has no d <= band (< 0: run all)")->capture_default_str();
  cmd->add_option("--threads", options->threads, "CPU threads (0 = all)")->capture_default_str();
  cmd->add_option("--seed", options->seed, "seed of the random weights")->capture_default_str();
  cmd->add_option("--weights", options->weights_path, "weight file (weights/FORMAT.md) instead of random weights");
  cmd->callback([options] { runUNetGridBench(*options); });
});

}  // namespace

}  // namespace nvd::bench
