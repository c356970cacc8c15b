// nvd-bench unet: the full NVD-Net U-Net on N deterministic UDF-like 32^3 patches, with the
// CPU reference and every registered runner (torch, later vulkan), same weights, same
// threads, same process. Prints one JSON object; fields of runners that are not built are null.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/bench_registry.h"
#include "bench/synthetic_patches.h"
#include "bench/unet_runners.h"
#include "core/error.h"
#include "net/backend.h"
#include "net/folded.h"
#include "net/weights.h"

namespace nvd::bench {

namespace {

struct UNetBenchOptions {
  bool json = false;  // the output is always JSON; the flag is accepted for uniform scripts
  int patches = 8;
  int width = 0;  // 0: the weight file's, or the paper's 16 for random weights
  int batch = 4;
  int repeats = 3;  // timed runs of every fast runner; the best is reported
  int threads = 0;  // 0 = TBB's default concurrency
  uint64_t seed = 1;
  std::string weights_path;
  std::vector<std::string> only;  // runner keys to time (empty: all)
  // Patches the CPU reference runs and the errors are measured on (0: all). A GPU runs
  // thousands of patches in the time the reference takes for a few dozen.
  int reference_patches = 0;
};

struct Timing {
  double seconds = 0.0;
  double process_cpu_seconds = 0.0;  // all threads of this process; on a shared, loaded machine
                                     // it shows how much of the wall time the run really got
  std::vector<float> logits;
};

Timing timeBackend(net::UNetBackend& backend, const std::vector<float>& inputs, int patches, int batch) {
  const net::UNetArchitecture& arch = backend.architecture();
  const size_t in_floats = size_t(arch.input_channels) * net::kPatchVoxels;
  const size_t out_floats = size_t(arch.output_channels) * net::kPatchVoxels;
  if (backend.maxBatch() > 0) batch = std::min(batch, backend.maxBatch());
  Timing t;
  t.logits.assign(size_t(patches) * out_floats, 0.f);
  const std::clock_t cpu_start = std::clock();
  const auto start = std::chrono::steady_clock::now();
  for (int first = 0; first < patches; first += batch) {
    const int count = std::min(batch, patches - first);
    backend.forward(inputs.data() + size_t(first) * in_floats, count, t.logits.data() + size_t(first) * out_floats);
  }
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.process_cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return t;
}

double maxAbsDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(double(a[i]) - double(b[i]));
    if (!(d <= m)) m = d;  // NaN propagates as NaN
  }
  return m;
}

double loadAverage1m() {
  std::ifstream f("/proc/loadavg");
  double v = -1.0;
  f >> v;
  return v;
}

// 2 FLOP per multiply-add of every conv on one 32^3 patch.
double gflopPerPatch(const net::FoldedUNet& net) {
  double flop = 0.0;
  auto add = [&](const net::ConvLayer& l, int edge) {
    flop += 2.0 * l.in_channels * l.out_channels * l.kernel * l.kernel * l.kernel * double(edge) * edge * edge;
  };
  add(net.stem, net::kPatchSize);
  for (int i = 0; i < net.architecture.depth; ++i) {
    const int edge = net::kPatchSize >> i;
    add(net.encoder[size_t(i)].first, edge);
    add(net.encoder[size_t(i)].second, edge);
    add(net.up[size_t(i)], edge);
    add(net.decoder[size_t(i)].first, edge);
    add(net.decoder[size_t(i)].second, edge);
  }
  add(net.head, net::kPatchSize);
  return flop * 1e-9;
}

void runUNetBench(const UNetBenchOptions& o) {
  if (o.patches < 1) throw Error("unet bench: --patches must be >= 1");
  if (o.batch < 1) throw Error("unet bench: --batch must be >= 1");
  if (o.repeats < 1) throw Error("unet bench: --repeats must be >= 1");
  std::unique_ptr<tbb::global_control> thread_limit;
  if (o.threads > 0)
    thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  const int threads = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));

  net::UNetArchitecture arch = net::paperArchitecture();
  if (o.width > 0) arch.base_width = o.width;
  // A weight file brings its own architecture (the shipped one is base 8); --width checks it.
  const net::UNetWeights weights = o.weights_path.empty() ? net::randomUNetWeights(arch, o.seed)
                                   : o.width > 0          ? net::readUNetWeights(o.weights_path, arch)
                                                          : net::readUNetWeights(o.weights_path);
  arch = weights.architecture;
  const net::FoldedUNet folded = net::foldBatchNorm(weights);
  const std::vector<float> inputs = syntheticUdfPatches(o.patches);
  const double load_before = loadAverage1m();

  const int reference_patches = o.reference_patches > 0 ? std::min(o.reference_patches, o.patches) : o.patches;
  net::CpuReferenceBackend reference(folded);
  const Timing ref = timeBackend(reference, inputs, reference_patches, o.batch);
  double max_abs_logit = 0.0;
  for (float v : ref.logits) max_abs_logit = std::max(max_abs_logit, double(std::abs(v)));

  nlohmann::ordered_json out;
  out["bench"] = "unet";
  out["device"] = reference.device();
  out["threads"] = threads;
  out["architecture"] = arch.describe();
  out["parameters"] = net::trainableParameterCount(arch);
  out["gflop_per_patch"] = gflopPerPatch(folded);
  out["weights"] = o.weights_path.empty() ? "random seed " + std::to_string(o.seed) : o.weights_path;
  out["patches"] = o.patches;
  out["batch"] = o.batch;
  out["repeats"] = o.repeats;
  out["cpu_ref_seconds"] = ref.seconds;
  out["cpu_ref_process_cpu_seconds"] = ref.process_cpu_seconds;
  out["cpu_ref_patches"] = reference_patches;
  out["cpu_ref_patches_per_s"] = reference_patches / ref.seconds;
  out["cpu_ref_max_abs_logit"] = max_abs_logit;

  // Every runner key gets the same fields; torch and vulkan always appear (null when absent).
  std::map<std::string, double> patches_per_s;
  std::vector<std::string> keys{"torch", "vulkan"};
  for (const UNetRunner& r : unetRunnerRegistry())
    if (std::find(keys.begin(), keys.end(), r.key) == keys.end()) keys.push_back(r.key);
  struct Runner {
    std::string key;
    std::unique_ptr<net::UNetBackend> backend;
    Timing best;
    std::vector<double> seconds;  // every timed round
  };
  std::vector<Runner> runners;
  for (const std::string& key : keys) {
    out[key + "_device"] = nullptr;
    out[key + "_seconds"] = nullptr;
    out[key + "_process_cpu_seconds"] = nullptr;
    out[key + "_patches_per_s"] = nullptr;
    out["max_abs_err_" + key + "_vs_cpu_ref"] = nullptr;
    auto it = std::find_if(unetRunnerRegistry().begin(), unetRunnerRegistry().end(),
                           [&](const UNetRunner& r) { return r.key == key; });
    if (it == unetRunnerRegistry().end()) {
      out[key + "_unavailable"] = "not built into this nvd-bench";
      continue;
    }
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), key) == o.only.end()) {
      out[key + "_unavailable"] = "not selected (--runners)";
      continue;
    }
    std::string why;
    std::unique_ptr<net::UNetBackend> backend = it->create(UNetRunnerContext{weights, folded, threads}, why);
    if (!backend) {
      out[key + "_unavailable"] = why.empty() ? "runner declined" : why;
      continue;
    }
    // Warm-up with a whole batch: lazy initialisation, allocation and per-shape setup (oneDNN
    // primitives, Vulkan pipelines) are not timed.
    timeBackend(*backend, inputs, std::min(o.batch, o.patches), o.batch);
    runners.push_back({key, std::move(backend), {}, {}});
  }
  // The runners take turns, round after round, so a slow spell of this shared machine hits
  // them alike; each runner's speed is its best round.
  for (int round = 0; round < o.repeats; ++round)
    for (Runner& r : runners) {
      Timing t = timeBackend(*r.backend, inputs, o.patches, o.batch);
      r.seconds.push_back(t.seconds);
      if (round == 0 || t.seconds < r.best.seconds) r.best = std::move(t);
    }
  for (const Runner& r : runners) {
    out[r.key + "_device"] = r.backend->device();
    out[r.key + "_seconds"] = r.best.seconds;
    out[r.key + "_seconds_every_round"] = r.seconds;
    out[r.key + "_process_cpu_seconds"] = r.best.process_cpu_seconds;
    out[r.key + "_patches_per_s"] = patches_per_s[r.key] = o.patches / r.best.seconds;
    // Over the reference's patches, the first ones of the runner's.
    out["max_abs_err_" + r.key + "_vs_cpu_ref"] = maxAbsDifference(ref.logits, r.best.logits);
  }
  out["max_abs_err_vs_cpu_ref"] = out["max_abs_err_torch_vs_cpu_ref"];
  out["ratio_vs_torch"] = nullptr;
  if (patches_per_s.count("vulkan") && patches_per_s.count("torch"))
    out["ratio_vs_torch"] = patches_per_s["vulkan"] / patches_per_s["torch"];
  out["load_average_1m_before"] = load_before;
  out["load_average_1m_after"] = loadAverage1m();
  std::cout << out.dump(2) << std::endl;
}

const Registrar unet_bench([](CLI::App& app) {
  auto options = std::make_shared<UNetBenchOptions>();
  CLI::App* cmd = app.add_subcommand("unet", "U-Net patches/s: CPU reference vs libtorch (vs Vulkan when plugged in)");
  cmd->add_flag("--json", options->json, "print JSON (always on)");
  cmd->add_option("--patches", options->patches, "number of 32^3 patches")->capture_default_str();
  cmd->add_option("--width", options->width, "base channel width (0: the weight file's, else the paper's 16)")
      ->capture_default_str();
  cmd->add_option("--batch", options->batch, "patches per backend call")->capture_default_str();
  cmd->add_option("--repeats", options->repeats, "timed rounds, runners taking turns (best kept; the CPU reference runs once)")
      ->capture_default_str();
  cmd->add_option("--threads", options->threads, "CPU threads for every runner (0 = all)")->capture_default_str();
  cmd->add_option("--seed", options->seed, "seed of the random weights")->capture_default_str();
  cmd->add_option("--runners", options->only, "runner keys to time, e.g. torch vulkan (default: all)")->delimiter(',');
  cmd->add_option("--reference-patches", options->reference_patches,
                  "patches the CPU reference runs and errors are measured on (0 = all)")
      ->capture_default_str();
  cmd->add_option("--weights", options->weights_path, "weight file (weights/FORMAT.md) instead of random weights");
  cmd->callback([options] { runUNetBench(*options); });
});

}  // namespace

}  // namespace nvd::bench
