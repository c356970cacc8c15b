// nvd-torch-unet-bench: forward passes of an nvd weight file on libtorch (train/torch_unet.h),
// timed per numeric mode, so a GPU machine that has only PyTorch says how fast NVD-Net runs
// there (train/gpu/). One line per mode; with --json, one JSON object per line:
//   {"tool":"nvd-torch-unet-bench","device":"cuda","mode":"fp16","batch":16,
//    "architecture":"...","input":"random","iterations":N,"seconds":S,
//    "ms_per_batch":M,"patches_per_s":P,"max_abs_diff_vs_fp32":E}
// max_abs_diff_vs_fp32 compares the mode's probabilities with fp32's on the same batch, so a
// fast mode that changes the answer shows it. Modes: fp32 (TF32 off), tf32 (cuda), fp16
// (cuda), bf16, and each of those with "-cl" (channels-last 3D weights and input).
#include <c10/util/Exception.h>

#include <ATen/Context.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "net/weights.h"
#include "train/patch_store.h"
#include "train/torch_device.h"
#include "train/tool_main.h"
#include "train/torch_unet.h"

namespace {

using nvd::train::UNet3D;

struct BenchOptions {
  std::string weights, device = "auto", data, modes = "all";
  int batch = 16, threads = 0;
  double seconds = 3.0;
  bool json = false;
};

struct Mode {
  std::string name;
  torch::ScalarType type = torch::kFloat32;
  bool tf32 = false, channels_last = false;
};

std::vector<Mode> modesFor(const torch::Device& device, const std::string& wanted) {
  std::vector<Mode> all = {{"fp32", torch::kFloat32, false, false}};
  if (device.is_cuda()) {
    all.push_back({"tf32", torch::kFloat32, true, false});
    all.push_back({"fp16", torch::kHalf, false, false});
  }
  all.push_back({"bf16", torch::kBFloat16, device.is_cuda(), false});
  const size_t plain = all.size();
  for (size_t m = 0; m < plain; ++m) {
    Mode cl = all[m];
    cl.name += "-cl";
    cl.channels_last = true;
    all.push_back(cl);
  }
  if (wanted == "all") return all;
  std::vector<Mode> chosen;
  std::stringstream list(wanted);
  for (std::string name; std::getline(list, name, ',');) {
    bool found = false;
    for (const Mode& mode : all) found = found || (mode.name == name && (chosen.push_back(mode), true));
    if (!found) throw nvd::Error("--modes: " + name + " is not a mode on this device (all: fp32, bf16, and on cuda tf32, fp16; each also with -cl)");
  }
  return chosen;
}

// The first `batch` patches of a .nvdp folder (repeated when it holds fewer), or random
// features of the same shape: a convolution's time does not depend on the values.
torch::Tensor benchInput(const BenchOptions& o) {
  const int64_t s = nvd::train::kPatchEdge, c = nvd::train::kFeatureChannels;
  if (o.data.empty()) {
    torch::manual_seed(1);
    return torch::randn({o.batch, c, s, s, s});
  }
  nvd::train::PatchFolder folder(o.data);
  folder.rescan();
  const std::vector<nvd::train::PatchRef> refs = folder.allPatches();
  if (refs.empty()) throw nvd::Error("--data " + o.data + " holds no .nvdp patch");
  torch::Tensor input = torch::empty({o.batch, c, s, s, s});
  for (int64_t n = 0; n < o.batch; ++n)
    folder.decodeFeatures(refs[size_t(n) % refs.size()], input.data_ptr<float>() + n * c * nvd::train::kPatchVoxelCount);
  return input;
}

void synchronize(const torch::Device& device) {
  if (device.is_cuda()) torch::cuda::synchronize();
}

// A copy of the network in the mode's type and memory layout, in eval mode.
UNet3D modelFor(const nvd::net::UNetWeights& weights, const Mode& mode, const torch::Device& device) {
  UNet3D model(weights.architecture);
  nvd::train::loadUNetWeights(model, weights);
  model->eval();
  model->to(device, mode.type);
  if (mode.channels_last) {
    torch::NoGradGuard no_grad;
    for (torch::Tensor& p : model->parameters())
      if (p.dim() == 5) p.set_data(p.contiguous(torch::MemoryFormat::ChannelsLast3d));
  }
  return model;
}

// Times one mode and prints its line; `reference` is fp32's probabilities once fp32 has run.
void benchMode(const BenchOptions& o, const Mode& mode, const nvd::net::UNetWeights& weights,
               const torch::Device& device, const torch::Tensor& input, torch::Tensor& reference) {
  const std::string input_kind = o.data.empty() ? "random" : "patches";
  at::globalContext().setAllowTF32CuDNN(mode.tf32);
  at::globalContext().setAllowTF32CuBLAS(mode.tf32);
  UNet3D model = modelFor(weights, mode, device);
  torch::Tensor x = input.to(mode.type);
  if (mode.channels_last) x = x.contiguous(torch::MemoryFormat::ChannelsLast3d);
  torch::NoGradGuard no_grad;
  torch::Tensor probabilities;
  for (int warm = 0; warm < 3; ++warm) probabilities = torch::sigmoid(model->forward(x));  // cuDNN's algorithm search
  synchronize(device);
  int iterations = 0;
  const auto start = std::chrono::steady_clock::now();
  double seconds = 0.0;
  while (iterations < 3 || seconds < o.seconds) {
    probabilities = torch::sigmoid(model->forward(x));
    synchronize(device);
    ++iterations;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const torch::Tensor result = probabilities.to(torch::kCPU, torch::kFloat32).contiguous();
  if (!reference.defined()) reference = mode.name == "fp32" ? result : torch::Tensor();
  const double difference =
      reference.defined() ? (result - reference).abs().max().item<double>() : -1.0;  // -1: no fp32 run first
  const double ms = 1000.0 * seconds / iterations, rate = double(o.batch) * iterations / seconds;
  if (o.json)
    std::printf("{\"tool\":\"nvd-torch-unet-bench\",\"device\":\"%s\",\"mode\":\"%s\",\"batch\":%d,"
                "\"architecture\":\"%s\",\"input\":\"%s\",\"iterations\":%d,\"seconds\":%.4f,"
                "\"ms_per_batch\":%.4f,\"patches_per_s\":%.3f,\"max_abs_diff_vs_fp32\":%.3g}\n",
                device.is_cuda() ? "cuda" : "cpu", mode.name.c_str(), o.batch,
                weights.architecture.describe().c_str(), input_kind.c_str(), iterations, seconds, ms, rate,
                difference);
  else
    std::printf("%-8s %s batch %d: %.2f ms per batch, %.1f patches/s (%d iterations), max |p - p_fp32| %.3g\n",
                mode.name.c_str(), nvd::train::describeDevice(device).c_str(), o.batch, ms, rate, iterations,
                difference);
  std::fflush(stdout);
}

void runBench(const BenchOptions& o) {
  if (o.batch < 1) throw nvd::Error("--batch must be at least 1");
  if (!(o.seconds > 0.0)) throw nvd::Error("--seconds must be positive");
  if (o.threads > 0) torch::set_num_threads(o.threads);
  const torch::Device device = nvd::train::trainingDevice(o.device);
  const nvd::net::UNetWeights weights = nvd::net::readUNetWeights(o.weights);
  const torch::Tensor input = benchInput(o).to(device);
  torch::Tensor reference;
  for (const Mode& mode : modesFor(device, o.modes)) {
    // A mode this libtorch lacks (Debian's 1.13 has no bf16 3D max-pooling on the CPU) is
    // reported in its line and skipped; the others still run.
    try {
      benchMode(o, mode, weights, device, input, reference);
    } catch (const c10::Error& e) {
      if (mode.name == "fp32") throw;  // the baseline: a real failure
      std::string line = nvd::train::torchErrorText(e);
      for (char& c : line)
        if (c == '"' || c == '\\') c = '\'';
      if (o.json)
        std::printf("{\"tool\":\"nvd-torch-unet-bench\",\"device\":\"%s\",\"mode\":\"%s\",\"error\":\"%s\"}\n",
                    device.is_cuda() ? "cuda" : "cpu", mode.name.c_str(), line.c_str());
      else
        std::printf("%-8s not available: %s\n", mode.name.c_str(), line.c_str());
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvd-torch-unet-bench: times NVD-Net forward passes of a .nvdw file on libtorch, per numeric mode"};
  BenchOptions o;
  app.add_option("--weights", o.weights, ".nvdw weight file")->required()->check(CLI::ExistingFile);
  app.add_option("--device", o.device, "auto, cpu or cuda")->capture_default_str();
  app.add_option("--batch", o.batch, "patches per forward pass")->capture_default_str();
  app.add_option("--seconds", o.seconds, "timed seconds per mode (after 3 warm-up passes)")->capture_default_str();
  app.add_option("--modes", o.modes, "all, or a comma list: fp32,tf32,fp16,bf16 and their -cl forms")
      ->capture_default_str();
  app.add_option("--data", o.data, "folder of .nvdp patches to run (default: random features)");
  app.add_option("--threads", o.threads, "libtorch CPU threads (0: libtorch's default)")->capture_default_str();
  app.add_flag("--json", o.json, "one JSON object per mode and line");
  return nvd::train::runToolMain(
      app, "nvd-torch-unet-bench", argc, argv,
      [&] {
        runBench(o);
        return 0;
      },
      nvd::train::torchAwareErrorText);
}
