#pragma once
// Extra ways to run the U-Net that `nvd-bench unet` times and checks against the CPU
// reference. Each registers under a key; the bench reports <key>_patches_per_s,
// <key>_seconds, <key>_device and max_abs_err_<key>_vs_cpu_ref. libtorch registers "torch"
// (bench/torch_unet.cpp, only built when libtorch is found); the Vulkan engine plugs in by
// adding a bench/bench_unet_<x>.cpp with a static UNetRunnerRegistrar under key "vulkan"
// that returns its net::UNetBackend built from ctx.folded (bench/CMakeLists.txt links every
// nvd_* library that exists, nvd_engine included). ratio_vs_torch = vulkan / torch.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "net/backend.h"
#include "net/folded.h"
#include "net/weights.h"

namespace nvd::bench {

struct UNetRunnerContext {
  const net::UNetWeights& weights;  // unfolded, PyTorch names (for frameworks with real BN)
  const net::FoldedUNet& folded;    // BN folded (what our own backends consume)
  int threads;                      // CPU threads every runner should use
};

struct UNetRunner {
  std::string key;
  // Returns the backend, or nullptr when it cannot run here (the fields are then null and a
  // "<key>_unavailable" reason may be given through `why`).
  std::function<std::unique_ptr<net::UNetBackend>(const UNetRunnerContext& ctx, std::string& why)> create;
};

std::vector<UNetRunner>& unetRunnerRegistry();

struct UNetRunnerRegistrar {
  explicit UNetRunnerRegistrar(UNetRunner runner) { unetRunnerRegistry().push_back(std::move(runner)); }
};

}  // namespace nvd::bench
