#pragma once
// The files of a training run folder that hold a network:
//   checkpoint.pt  everything a fit needs to continue exactly where it stopped: the model
//                  (parameters, BN running statistics and batch counts), Adam's moments and
//                  step counts, the run state below (step, the data order and its generator)
//                  and the architecture;
//   best.pt        the model of the best validation F1 so far, with the same run state but
//                  no optimizer.
// Both are libtorch archives (torch::serialize), written to "<path>.tmp" and renamed into
// place, so a stopped run always leaves the previous complete file.
#include <memory>
#include <string>

#include "net/architecture.h"
#include "train/torch_unet.h"

namespace nvd::train {

struct RunState {
  net::UNetArchitecture architecture;
  int64_t step = 0;      // optimizer steps taken
  double seconds = 0.0;  // wall time of the fit so far, every run of it together
  int batch = 8;         // patches per step
  double learning_rate = 1e-4;
  int64_t val_every = 200;         // validation cadence (0: none)
  int64_t checkpoint_every = 100;  // checkpoint cadence (0: only at the end)
  double best_f1 = -1.0;           // best validation F1 (-1: no validation yet)
  int64_t best_step = -1;
  std::string sampler;   // EpochSampler::serialize()
  std::string data_dir;  // absolute; export takes its parity patches from data_dir/val
};

struct LoadedRun {
  RunState state;
  UNet3D model{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;  // only when asked for (checkpoint.pt)
};

// `optimizer` may be null (best.pt).
void writeRunFile(const std::string& path, const UNet3D& model, const torch::optim::Adam* optimizer,
                  const RunState& state);
// Builds the model with the file's architecture; with `with_optimizer`, also an Adam over its
// parameters with the stored state. Throws nvd::Error naming the file when it does not read.
LoadedRun readRunFile(const std::string& path, bool with_optimizer, const torch::Device& device = torch::kCPU);

}  // namespace nvd::train
