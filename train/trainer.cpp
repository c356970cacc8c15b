#include "train/trainer.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/error.h"
#include "io/npy.h"
#include "net/weights.h"
#include "train/checkpoint.h"
#include "train/cube_symmetry.h"
#include "train/epoch_sampler.h"
#include "train/focal_loss.h"
#include "train/torch_device.h"

namespace nvd::train {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTrainCsvHeader = "step,seconds,loss,patches_per_s";

volatile std::sig_atomic_t g_stop_signal = 0;
void rememberStopSignal(int signal) { g_stop_signal = signal; }

// SIGINT/SIGTERM only set a flag while a fit runs: the step in flight completes and the
// checkpoint is written before the fit returns. The previous handlers come back afterwards.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = rememberStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  int received() const { return g_stop_signal; }

 private:
  struct sigaction previous_int_ = {};
  struct sigaction previous_term_ = {};
};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

fs::path existingSubfolder(const std::string& data_dir, const char* name) {
  std::error_code error;
  if (!fs::is_directory(data_dir, error)) throw Error("data folder " + data_dir + " does not exist");
  const fs::path folder = fs::path(data_dir) / name;
  if (!fs::is_directory(folder, error))
    throw Error("data folder " + data_dir + " has no " + name + "/ folder (expected " + name + "/*.nvdp)");
  return folder;
}

// A CSV whose rows start with a step: rows past `step` (written after the checkpoint a resumed
// run starts from) are dropped, so the log matches the run's state again.
void keepRowsUpToStep(const fs::path& path, const std::string& header, int64_t step) {
  std::vector<std::string> rows;
  if (std::ifstream in{path}) {
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
      char* end = nullptr;
      const long long row_step = std::strtoll(line.c_str(), &end, 10);
      if (end != line.c_str() && row_step <= step) rows.push_back(line);
    }
  }
  const fs::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << header << '\n';
    for (const std::string& row : rows) out << row << '\n';
    if (!out) throw Error("cannot write " + temporary.string());
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) throw Error("cannot rename " + temporary.string() + " to " + path.string() + " (" + error.message() + ")");
}

class CsvLog {
 public:
  explicit CsvLog(const fs::path& path) : path_(path), out_(path, std::ios::app) {
    if (!out_) throw Error("cannot open " + path.string() + " for appending");
  }
  void row(const std::string& line) {
    out_ << line << '\n';
    out_.flush();
    if (!out_) throw Error("cannot write " + path_.string());
  }

 private:
  fs::path path_;
  std::ofstream out_;
};

struct Batch {
  torch::Tensor features, targets, band;  // (B,4,32³), (B,1,32³), (B,1,32³)
};

// The next `count` samples, each under its random cube symmetry. The samples are drawn in
// order, then decoded and transformed on libtorch's threads: on a GPU the one-thread copy took
// as long as the step it feeds, and each sample fills only its own slice, so the batch is the
// same at any thread count.
Batch nextBatch(EpochSampler& sampler, PatchFolder& folder, int count) {
  const int64_t s = kPatchEdge;
  Batch batch{torch::empty({count, kFeatureChannels, s, s, s}, torch::kFloat32),
              torch::empty({count, 1, s, s, s}, torch::kFloat32), torch::empty({count, 1, s, s, s}, torch::kFloat32)};
  std::vector<Sample> samples;
  for (int n = 0; n < count; ++n) samples.push_back(sampler.next(folder));
  float* features_data = batch.features.data_ptr<float>();
  float* targets_data = batch.targets.data_ptr<float>();
  float* band_data = batch.band.data_ptr<float>();
  at::parallel_for(0, count, 1, [&](int64_t first, int64_t end) {
    std::vector<float> decoded(size_t(kFeatureChannels) * kPatchVoxelCount);
    std::vector<uint8_t> boundary(kPatchVoxelCount);
    for (int64_t n = first; n < end; ++n) {
      const Sample& sample = samples[size_t(n)];
      const CubeSymmetry symmetry = CubeSymmetry::fromIndex(sample.symmetry);
      const StoredPatch& patch = folder.patch(sample.patch);
      float* features = features_data + n * kFeatureChannels * kPatchVoxelCount;
      folder.decodeFeatures(sample.patch, decoded.data());
      transformPatchFeatures(symmetry, decoded.data(), features);
      transformPatchFlags(symmetry, patch.boundary.data(), boundary.data());
      std::copy(boundary.begin(), boundary.end(), targets_data + n * kPatchVoxelCount);
      bandMask(features, patch.band, band_data + n * kPatchVoxelCount);
    }
  });
  return batch;
}

void checkPositive(int64_t value, const char* flag) {
  if (value < 1) throw Error(std::string(flag) + " must be at least 1, got " + std::to_string(value));
}

void requireSame(int given, int stored, const char* flag, const std::string& run_dir) {
  if (given != stored)
    throw Error("run " + run_dir + " was started with " + flag + " " + std::to_string(stored) + ", " + flag + " " +
                std::to_string(given) + " disagrees (drop the flag or use another --run)");
}

void checkFitOptions(const FitOptions& options) {
  if (options.batch) checkPositive(*options.batch, "--batch");
  checkPositive(options.threads, "--threads");
  if (options.learning_rate && !(*options.learning_rate > 0.0)) throw Error("--lr must be positive");
  if (options.steps && *options.steps < 0) throw Error("--steps must not be negative");
  if (options.hours && !(*options.hours >= 0.0)) throw Error("--hours must not be negative");
  if (options.val_every.value_or(0) < 0 || options.checkpoint_every.value_or(0) < 0)
    throw Error("--val-every and --checkpoint-every must not be negative");
}

// What a fit trains and carries from one invocation to the next.
struct TrainingRun {
  RunState state;
  UNet3D model{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;
  std::optional<EpochSampler> sampler;
};

// The run of checkpoint.pt, its architecture checked against the flags and the flags given
// replacing its batch, learning rate and intervals.
TrainingRun resumeRun(const FitOptions& options, const fs::path& checkpoint_path, const torch::Device& device,
                      std::ostream& log) {
  if (!options.init_weights.empty())
    throw Error("--init starts a new run, but " + options.run_dir + " already holds checkpoint.pt (resume without --init)");
  LoadedRun loaded = readRunFile(checkpoint_path.string(), true, device);
  TrainingRun run;
  RunState& state = run.state;
  state = loaded.state;
  if (options.width) requireSame(*options.width, state.architecture.base_width, "--width", options.run_dir);
  if (options.depth) requireSame(*options.depth, state.architecture.depth, "--depth", options.run_dir);
  run.model = loaded.model;
  run.optimizer = std::move(loaded.optimizer);
  run.sampler = EpochSampler::deserialize(state.sampler, checkpoint_path.string());
  if (options.batch) state.batch = *options.batch;
  if (options.learning_rate) state.learning_rate = *options.learning_rate;
  if (options.val_every) state.val_every = *options.val_every;
  if (options.checkpoint_every) state.checkpoint_every = *options.checkpoint_every;
  for (auto& group : run.optimizer->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(state.learning_rate);
  log << "resuming " << options.run_dir << " at step " << state.step << " (" << state.architecture.describe()
      << ", epoch " << run.sampler->epoch() << ")\n";
  return run;
}

// A new run: random weights from the seed, or those of --init.
TrainingRun startRun(const FitOptions& options, const fs::path& best_path, const torch::Device& device,
                     std::ostream& log) {
  TrainingRun run;
  RunState& state = run.state;
  std::optional<net::UNetWeights> init;
  if (!options.init_weights.empty()) {
    init = net::readUNetWeights(options.init_weights);
    if ((options.width && *options.width != init->architecture.base_width) ||
        (options.depth && *options.depth != init->architecture.depth))
      throw Error("--init " + options.init_weights + " holds " + init->architecture.describe() +
                  ", which --width/--depth contradict (drop them)");
    state.architecture = init->architecture;
  } else {
    state.architecture.base_width = options.width.value_or(8);
    state.architecture.depth = options.depth.value_or(4);
  }
  state.architecture.validate("nvd-train fit");
  state.batch = options.batch.value_or(8);
  state.learning_rate = options.learning_rate.value_or(1e-4);
  state.val_every = options.val_every.value_or(200);
  state.checkpoint_every = options.checkpoint_every.value_or(100);
  torch::manual_seed(options.seed);  // the initial weights
  run.model = UNet3D(state.architecture);
  if (init) loadUNetWeights(run.model, *init);
  run.model->to(device);
  run.optimizer =
      std::make_unique<torch::optim::Adam>(run.model->parameters(), torch::optim::AdamOptions(state.learning_rate));
  run.sampler.emplace(options.seed);
  std::error_code error;
  fs::remove(best_path, error);  // left by an attempt that stopped before its first checkpoint
  log << "new run " << options.run_dir << ": " << state.architecture.describe() << ", "
      << net::trainableParameterCount(state.architecture) << " trainable parameters"
      << (init ? ", starting from " + options.init_weights : std::string()) << "\n";
  return run;
}

// The steps of one invocation: each logged to train.csv, validated every val_every steps
// (best.pt keeps the best validation F1), checkpointed every checkpoint_every steps and when
// it stops (--steps, --hours or a stop signal).
class FitLoop {
 public:
  FitLoop(TrainingRun& run, const FitOptions& options, const fs::path& run_dir, std::ostream& log)
      : run_(run),
        options_(options),
        checkpoint_path_(run_dir / "checkpoint.pt"),
        best_path_(run_dir / "best.pt"),
        log_(log),
        train_csv_(keptRows(run_dir / "train.csv", kTrainCsvHeader, run.state.step)),
        val_csv_(keptRows(run_dir / "val.csv", validationCsvHeader(), run.state.step)) {}

  // Returns the stop signal that ended it, or 0.
  int run(PatchFolder& train_folder, PatchFolder& val_folder, const torch::Device& device) {
    RunState& state = run_.state;
    const StopSignals stop_signals;
    start_ = std::chrono::steady_clock::now();
    seconds_before_ = state.seconds;
    // A resumed run's checkpoint already holds its state; a new run writes one even for 0 steps.
    saved_step_ = fs::exists(checkpoint_path_) ? state.step : -1;
    if (options_.steps && state.step >= *options_.steps)
      log_ << "run " << options_.run_dir << " is already at step " << state.step << " (--steps " << *options_.steps
           << ")\n";
    run_.model->train();
    while (!(options_.steps && state.step >= *options_.steps) && !stop_signals.received() &&
           !(options_.hours && secondsSince(start_) >= *options_.hours * 3600.0)) {
      trainStep(train_folder, device);
      if (state.val_every && state.step % state.val_every == 0) validateAndKeepBest(val_folder);
      if (state.checkpoint_every && state.step % state.checkpoint_every == 0) saveCheckpoint();
    }
    if (saved_step_ != state.step) saveCheckpoint();
    return stop_signals.received();
  }

 private:
  // The CSV log at `path` with the rows past `step` dropped, opened for appending.
  static fs::path keptRows(const fs::path& path, const std::string& header, int64_t step) {
    keepRowsUpToStep(path, header, step);
    return path;
  }

  double runSeconds() const { return seconds_before_ + secondsSince(start_); }

  void trainStep(PatchFolder& train_folder, const torch::Device& device) {
    RunState& state = run_.state;
    const auto step_start = std::chrono::steady_clock::now();
    Batch batch = nextBatch(*run_.sampler, train_folder, state.batch);
    run_.optimizer->zero_grad();
    torch::Tensor loss = bandFocalLoss(run_.model->forward(batch.features.to(device)), batch.targets.to(device),
                                       batch.band.to(device));
    loss.backward();
    run_.optimizer->step();
    ++state.step;
    const double loss_value = loss.item<double>();
    const double step_seconds = secondsSince(step_start);
    loss_sum_since_save_ += loss_value;
    ++steps_since_save_;
    char row[160];
    std::snprintf(row, sizeof row, "%lld,%.3f,%.7g,%.3f", (long long)state.step, runSeconds(), loss_value,
                  double(state.batch) / step_seconds);
    train_csv_.row(row);
  }

  void validateAndKeepBest(PatchFolder& val_folder) {
    RunState& state = run_.state;
    val_folder.rescan();
    if (val_folder.totalPatches() == 0) {
      log_ << "step " << state.step << ": validation skipped, " << val_folder.folder() << " holds no patch yet\n";
      return;
    }
    const ValidationReport report = validate(run_.model, val_folder, state.batch);
    val_csv_.row(validationCsvRow(state.step, report));
    const bool best = report.network.f1() > state.best_f1;
    log_ << "step " << state.step << ": " << describeValidation(report) << (best ? " (best)" : "") << '\n'
         << std::flush;
    if (!best) return;
    state.best_f1 = report.network.f1();
    state.best_step = state.step;
    state.seconds = runSeconds();
    state.sampler = run_.sampler->serialize();
    writeRunFile(best_path_.string(), run_.model, nullptr, state);
  }

  void saveCheckpoint() {
    RunState& state = run_.state;
    state.seconds = runSeconds();
    state.sampler = run_.sampler->serialize();
    writeRunFile(checkpoint_path_.string(), run_.model, run_.optimizer.get(), state);
    saved_step_ = state.step;
    char line[256];
    std::snprintf(line, sizeof line, "step %lld: mean loss %.5f over the last %lld steps, checkpoint written\n",
                  (long long)state.step, steps_since_save_ ? loss_sum_since_save_ / double(steps_since_save_) : 0.0,
                  (long long)steps_since_save_);
    log_ << line << std::flush;
    loss_sum_since_save_ = 0.0;
    steps_since_save_ = 0;
  }

  TrainingRun& run_;
  const FitOptions& options_;
  fs::path checkpoint_path_, best_path_;
  std::ostream& log_;
  CsvLog train_csv_, val_csv_;
  std::chrono::steady_clock::time_point start_;
  double seconds_before_ = 0;
  int64_t saved_step_ = -1;
  double loss_sum_since_save_ = 0.0;
  int64_t steps_since_save_ = 0;
};

}  // namespace

FitResult runFit(const FitOptions& options, std::ostream& log) {
  PatchFolder train_folder(existingSubfolder(options.data_dir, "train").string());
  PatchFolder val_folder(existingSubfolder(options.data_dir, "val").string());
  checkFitOptions(options);
  const torch::Device device = trainingDevice(options.device);

  std::error_code error;
  fs::create_directories(options.run_dir, error);
  if (!fs::is_directory(options.run_dir, error)) throw Error("cannot create run folder " + options.run_dir);
  const fs::path run_dir(options.run_dir);
  const fs::path checkpoint_path = run_dir / "checkpoint.pt";
  torch::set_num_threads(options.threads);

  TrainingRun run = fs::exists(checkpoint_path) ? resumeRun(options, checkpoint_path, device, log)
                                                : startRun(options, run_dir / "best.pt", device, log);
  RunState& state = run.state;
  state.data_dir = fs::absolute(options.data_dir).lexically_normal().string();
  FitLoop loop(run, options, run_dir, log);

  train_folder.rescan();
  val_folder.rescan();
  if (train_folder.totalPatches() == 0)
    throw Error("data folder " + options.data_dir + ": train/ holds no .nvdp patch");
  log << "train: " << train_folder.totalPatches() << " patches in " << train_folder.fileCount()
      << " files; val: " << val_folder.totalPatches() << " patches in " << val_folder.fileCount() << " files; batch "
      << state.batch << ", lr " << state.learning_rate << ", validation every " << state.val_every
      << ", checkpoint every " << state.checkpoint_every << " steps, " << options.threads << " threads, device "
      << describeDevice(device) << "\n";

  FitResult result;
  result.stop_signal = loop.run(train_folder, val_folder, device);
  result.step = state.step;
  if (result.stop_signal)
    log << "stopped by " << (result.stop_signal == SIGINT ? "SIGINT" : "SIGTERM") << " at step " << state.step << '\n';
  return result;
}

void runExport(const ExportOptions& options, std::ostream& log) {
  if (options.which != "best" && options.which != "last")
    throw Error("--which must be best or last, got " + options.which);
  const fs::path path = fs::path(options.run_dir) / (options.which == "best" ? "best.pt" : "checkpoint.pt");
  if (!fs::exists(path)) {
    if (!fs::is_directory(options.run_dir)) throw Error("run folder " + options.run_dir + " does not exist");
    throw Error("run " + options.run_dir + " has no " + path.filename().string() +
                (options.which == "best" ? " (no validation has run yet; --which last exports the checkpoint)" : ""));
  }
  torch::set_num_threads(options.threads);
  LoadedRun run = readRunFile(path.string(), false);
  run.model->eval();
  net::writeUNetWeights(options.out, saveUNetWeights(run.model));
  log << "wrote " << options.out << ": " << run.state.architecture.describe() << ", step " << run.state.step;
  if (options.which == "best") log << ", validation F1 " << run.state.best_f1;
  log << '\n';
  if (options.parity.empty()) return;

  if (fs::path(options.parity).extension() == ".npz")
    throw Error("parity output " + options.parity +
                ": give a folder (inputs.npy and probabilities.npy are written into it)");
  if (options.parity_patches < 1) throw Error("--parity-patches must be at least 1");
  const std::string data_dir = options.data_dir.empty() ? run.state.data_dir : options.data_dir;
  PatchFolder val_folder(existingSubfolder(data_dir, "val").string());
  val_folder.rescan();
  std::vector<PatchRef> refs = val_folder.allPatches();
  if (refs.empty()) throw Error("data folder " + data_dir + ": val/ holds no patch for the parity file");
  refs.resize(std::min(refs.size(), size_t(options.parity_patches)));
  const int64_t count = int64_t(refs.size()), s = kPatchEdge;
  torch::Tensor inputs = torch::empty({count, kFeatureChannels, s, s, s}, torch::kFloat32);
  for (int64_t n = 0; n < count; ++n)
    val_folder.decodeFeatures(refs[size_t(n)], inputs.data_ptr<float>() + n * kFeatureChannels * kPatchVoxelCount);
  torch::Tensor probabilities;
  {
    torch::NoGradGuard no_grad;
    probabilities = torch::sigmoid(run.model->forward(inputs)).contiguous();
  }
  std::error_code error;
  fs::create_directories(options.parity, error);
  if (!fs::is_directory(options.parity)) throw Error("cannot create parity folder " + options.parity);
  const size_t n = size_t(count);
  io::writeNpy((fs::path(options.parity) / "inputs.npy").string(), {n, size_t(kFeatureChannels), 32, 32, 32},
               inputs.data_ptr<float>());
  io::writeNpy((fs::path(options.parity) / "probabilities.npy").string(),
               {n, size_t(run.state.architecture.output_channels), 32, 32, 32}, probabilities.data_ptr<float>());
  log << "wrote " << options.parity << ": " << count << " patches of " << val_folder.folder()
      << " and libtorch's eval-mode probabilities\n";
}

ValidationReport runEvaluate(const std::string& weights_path, const std::string& patch_folder, int batch, int threads,
                             float distance_scale, const std::string& device) {
  checkPositive(batch, "--batch");
  checkPositive(threads, "--threads");
  PatchFolder folder(patch_folder);
  const net::UNetWeights weights = net::readUNetWeights(weights_path);
  folder.rescan();
  if (folder.totalPatches() == 0) throw Error("patch folder " + patch_folder + " holds no .nvdp patch");
  torch::set_num_threads(threads);
  UNet3D model(weights.architecture);
  loadUNetWeights(model, weights);
  model->to(trainingDevice(device));
  return validate(model, folder, batch, distance_scale);
}

}  // namespace nvd::train
