// nvd-train: trains NVD-Net on `nvd dataset` patches with libtorch and exports the result in
// nvd's weight format. Sub-commands: fit, export, evaluate, toy-data (train/trainer.h).
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "core/error.h"
#include "train/tool_main.h"
#include "train/torch_device.h"
#include "train/toy_patches.h"
#include "train/trainer.h"

namespace {

using nvd::train::ExportOptions;
using nvd::train::FitOptions;

// Integer/real flags whose absence means "the checkpoint's value" (FitOptions).
template <class T>
void keepIfGiven(const CLI::Option* option, const T& value, std::optional<T>& target) {
  if (option->count()) target = value;
}

constexpr const char* kDeviceHelp = "auto (CUDA when this libtorch sees a GPU, else the CPU), cpu or cuda";  // train/torch_device.h

struct FitFlags {
  FitOptions options;
  int width = 8, depth = 4, batch = 8;
  double learning_rate = 1e-4, hours = 0.0;
  int64_t steps = 0, val_every = 200, checkpoint_every = 100;
  CLI::Option *width_flag, *depth_flag, *batch_flag, *lr_flag, *steps_flag, *hours_flag, *val_flag, *checkpoint_flag;
};

void addFit(CLI::App& app, FitFlags& f, int& exit_code) {
  CLI::App* cmd =
      app.add_subcommand("fit", "train (or resume) a run folder on DIR/train/*.nvdp, validating on DIR/val");
  cmd->add_option("--data", f.options.data_dir, "data folder holding train/ and val/ (.nvdp files)")->required();
  cmd->add_option("--run", f.options.run_dir,
                  "run folder: checkpoint.pt, best.pt, train.csv, val.csv; resumed when it "
                  "holds a checkpoint")
      ->required();
  f.width_flag = cmd->add_option("--width", f.width, "base width of a new run (default 8; when resuming: must match)");
  f.depth_flag =
      cmd->add_option("--depth", f.depth, "encoder levels of a new run (default 4; when resuming: must match)");
  f.batch_flag = cmd->add_option("--batch", f.batch, "patches per step (default 8, or the checkpoint's)");
  f.lr_flag = cmd->add_option("--lr", f.learning_rate, "Adam learning rate (default 1e-4, or the checkpoint's)");
  f.steps_flag = cmd->add_option("--steps", f.steps, "stop when the run has taken this many steps in total");
  f.hours_flag = cmd->add_option("--hours", f.hours, "stop after this many hours of this invocation");
  cmd->add_option("--threads", f.options.threads, "libtorch CPU threads")->capture_default_str();
  cmd->add_option("--device", f.options.device, kDeviceHelp)
      ->capture_default_str();
  f.val_flag = cmd->add_option("--val-every", f.val_every,
                               "validate every N steps (default 200, or the checkpoint's; 0: never)");
  f.checkpoint_flag =
      cmd->add_option("--checkpoint-every", f.checkpoint_every,
                      "write checkpoint.pt every N steps (default 100, or the checkpoint's; 0: only at the end)");
  cmd->add_option("--init", f.options.init_weights,
                  "a new run starts from this weight file (e.g. weights/nvdnet.nvdw) instead of random weights")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", f.options.seed, "a new run's initial weights, data order and augmentation")
      ->capture_default_str();
  cmd->footer(
      "Stops at --steps, --hours, SIGINT or SIGTERM, always after writing checkpoint.pt. Exit 0 when it "
      "reached --steps or --hours, 128 + signal (130, 143) when stopped by one, 1 on an error.");
  cmd->callback([&f, &exit_code] {
    keepIfGiven(f.width_flag, f.width, f.options.width);
    keepIfGiven(f.depth_flag, f.depth, f.options.depth);
    keepIfGiven(f.batch_flag, f.batch, f.options.batch);
    keepIfGiven(f.lr_flag, f.learning_rate, f.options.learning_rate);
    keepIfGiven(f.steps_flag, f.steps, f.options.steps);
    keepIfGiven(f.hours_flag, f.hours, f.options.hours);
    keepIfGiven(f.val_flag, f.val_every, f.options.val_every);
    keepIfGiven(f.checkpoint_flag, f.checkpoint_every, f.options.checkpoint_every);
    const nvd::train::FitResult result = nvd::train::runFit(f.options, std::cout);
    exit_code = result.stop_signal ? 128 + result.stop_signal : 0;
  });
}

void addExport(CLI::App& app, ExportOptions& options) {
  CLI::App* cmd =
      app.add_subcommand("export", "write a run's network as an nvd weight file (+ a libtorch parity folder)");
  cmd->add_option("--run", options.run_dir, "run folder of nvd-train fit")->required();
  cmd->add_option("--which", options.which, "best (best.pt: best validation F1) or last (checkpoint.pt)")
      ->check(CLI::IsMember({"best", "last"}))
      ->capture_default_str();
  cmd->add_option("--out", options.out, "the .nvdw weight file to write")->required();
  cmd->add_option("--parity", options.parity,
                  "folder to write inputs.npy and probabilities.npy into (weights/FORMAT.md, Parity files)");
  cmd->add_option("--parity-patches", options.parity_patches, "validation patches in the parity folder")
      ->capture_default_str();
  cmd->add_option("--data", options.data_dir, "data folder whose val/ gives the parity patches (default: the run's)");
  cmd->add_option("--threads", options.threads, "libtorch CPU threads")->capture_default_str();
  cmd->callback([&options] { nvd::train::runExport(options, std::cout); });
}

struct EvaluateFlags {
  std::string weights, folder;
  int batch = 8, threads = 2;
  float distance_scale = 1.f;
  std::string device = "auto";
};

void addEvaluate(CLI::App& app, EvaluateFlags& f) {
  CLI::App* cmd =
      app.add_subcommand("evaluate", "the validation figures of a weight file over a folder of .nvdp patches");
  cmd->add_option("--weights", f.weights, ".nvdw weight file")->required();
  cmd->add_option("--data", f.folder, "folder of .nvdp files, e.g. DIR/val")->required();
  cmd->add_option("--batch", f.batch, "patches per forward pass")->capture_default_str();
  cmd->add_option("--threads", f.threads, "libtorch CPU threads")->capture_default_str();
  cmd->add_option("--distance-scale", f.distance_scale,
                  "multiply the d the network is given (not the band): 256/R tries voxel units on R-grid patches")
      ->capture_default_str();
  cmd->add_option("--device", f.device, kDeviceHelp)
      ->capture_default_str();
  cmd->callback([&f] {
    std::cout << nvd::train::describeValidation(
                     nvd::train::runEvaluate(f.weights, f.folder, f.batch, f.threads, f.distance_scale, f.device))
              << '\n';
  });
}

struct ToyDataFlags {
  std::string out;
  int train_files = 4, val_files = 1, patches = 8;
  uint64_t seed = 1;
};

void addToyData(CLI::App& app, ToyDataFlags& f) {
  CLI::App* cmd = app.add_subcommand(
      "toy-data", "write a small learnable synthetic patch set (random planes) for smoke runs and timing");
  cmd->add_option("--out", f.out, "data folder to write train/ and val/ into")->required();
  cmd->add_option("--train-files", f.train_files, ".nvdp files in train/")->capture_default_str();
  cmd->add_option("--val-files", f.val_files, ".nvdp files in val/")->capture_default_str();
  cmd->add_option("--patches", f.patches, "patches per file")->capture_default_str();
  cmd->add_option("--seed", f.seed, "generator seed")->capture_default_str();
  cmd->callback([&f] {
    nvd::train::writeToyDataset(f.out, f.train_files, f.val_files, f.patches, f.seed);
    std::cout << "wrote " << f.train_files << " train and " << f.val_files << " val files of " << f.patches
              << " patches into " << f.out << '\n';
  });
}

// libtorch's OpenMP threads spin at every barrier by default. When the cores are shared (the
// 2-core machine runs `nvd dataset` beside a fit), the spinning thread takes the core its
// partner needs: a width-8 step took 12 s instead of 1.0 s with 2 threads (measured). libgomp
// reads OMP_WAIT_POLICY when it is loaded, before main(), so the policy is set by starting
// this program again with it; a policy the user set is kept.
void preferSleepingOpenMpThreads(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY")) return;
  setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
  execv("/proc/self/exe", argv);  // only returns when it failed: go on with spinning threads
}

}  // namespace

int main(int argc, char** argv) {
  preferSleepingOpenMpThreads(argv);
  // Keep freed memory in the heap: libtorch allocates its tensors anew every step, and glibc
  // would otherwise hand the large blocks back to the kernel and page-fault them in again on
  // every step (the same setting as nvd-bench).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, -1);
  CLI::App app{"nvd-train: trains NVD-Net (libtorch, CPU) on nvd dataset patches and exports nvd weight files"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 error (one line on stderr, `nvd-train: error: ...`); 100-127 command-line "
      "usage error (CLI11's codes); fit: 128 + signal when stopped by SIGINT/SIGTERM (checkpoint written).");
  int exit_code = 0;
  FitFlags fit;
  ExportOptions export_options;
  EvaluateFlags evaluate;
  ToyDataFlags toy_data;
  addFit(app, fit, exit_code);
  addExport(app, export_options);
  addEvaluate(app, evaluate);
  addToyData(app, toy_data);
  // The sub-commands run inside the parse (their callbacks); fit sets exit_code on a signal.
  return nvd::train::runToolMain(
      app, "nvd-train", argc, argv, [&] { return exit_code; }, nvd::train::torchAwareErrorText);
}
