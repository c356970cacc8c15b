#pragma once
// What `nvd-train` runs: fit (train or resume a run folder), export (a run's network to nvd's
// weight format plus a libtorch parity file) and evaluate (the validation figures of any
// weight file). The CLI (train/nvd_train.cpp) only parses arguments into these.
//
// A run folder holds checkpoint.pt and best.pt (train/checkpoint.h), train.csv
// (step,seconds,loss,patches_per_s: one row per step) and val.csv (validationCsvHeader(): one
// row per validation).
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "train/validation.h"

namespace nvd::train {

struct FitOptions {
  std::string data_dir;  // holds train/*.nvdp and val/*.nvdp
  std::string run_dir;   // created when missing; resumed from when it holds checkpoint.pt
  // Unset: the checkpoint's value when resuming, else the default in the comment. Set and
  // resuming: the architecture must equal the checkpoint's; the others replace its values.
  std::optional<int> width;             // 8
  std::optional<int> depth;             // 4
  std::optional<int> batch;             // 8
  std::optional<double> learning_rate;  // 1e-4
  std::optional<int64_t> steps;         // stop when the run reaches this many steps in total
  std::optional<double> hours;          // stop after this much wall time in this invocation
  int threads = 2;  // libtorch threads; a resumed run repeats an uninterrupted one bit for bit at the same count
  std::string device = "auto";  // train/torch_device.h; bit-for-bit resumption is checked on the CPU
  std::optional<int64_t> val_every;         // 200; 0: never validate
  std::optional<int64_t> checkpoint_every;  // 100; 0: only when the fit stops
  uint64_t seed = 1;                        // new runs only: initial weights, data order, augmentation
  // New runs only: start from this weight file (e.g. the shipped weights/nvdnet.nvdw) instead of
  // random weights; its architecture is the run's (--width/--depth, when given, must match it).
  // Adam's moments and the step count start afresh.
  std::string init_weights;
};

struct FitResult {
  int64_t step = 0;     // steps of the run when the fit stopped
  int stop_signal = 0;  // SIGINT or SIGTERM when a signal stopped it, else 0
};

// Stops at --steps, --hours, SIGINT or SIGTERM, after writing the checkpoint. Progress goes to
// `log`. Throws nvd::Error (one line) on bad options, data or run folder.
FitResult runFit(const FitOptions& options, std::ostream& log);

struct ExportOptions {
  std::string run_dir;
  std::string which = "best";  // "best" (best.pt) or "last" (checkpoint.pt)
  std::string out;             // the .nvdw file
  std::string parity;          // folder for the parity arrays; empty: none
  int parity_patches = 4;
  std::string data_dir;  // where the parity patches come from (val/); empty: the run's
  int threads = 2;       // libtorch threads; a resumed run repeats an uninterrupted one bit for bit at the same count
};

// Writes the eval-mode network with net::writeUNetWeights and, when asked, the parity folder:
//   inputs.npy         float32 (N, 4, 32, 32, 32)  the first N patches of data_dir/val
//   probabilities.npy  float32 (N, 1, 32, 32, 32)  libtorch's eval-mode sigmoid of the logits
// (weights/FORMAT.md, "Parity files").
void runExport(const ExportOptions& options, std::ostream& log);

// The validation figures of a weight file over every patch of `patch_folder`.
ValidationReport runEvaluate(const std::string& weights_path, const std::string& patch_folder, int batch, int threads,
                             float distance_scale = 1.f, const std::string& device = "auto");

}  // namespace nvd::train
