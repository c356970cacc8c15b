// `nvd dataset -o DIR --split train|val --first SEED --count N`: NVD-Net training patches
// of the synthetic parts of those seeds, DIR/<split>/<seed>.nvdp (train/build_patches.h,
// train/patch_file.h). Resumable: a seed whose file is already there and readable is
// skipped. A seed that yields no part is reported in one line and skipped; an I/O failure
// stops the run.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cli/command.h"
#include "core/error.h"
#include "synth/seed_split.h"
#include "train/build_patches.h"
#include "train/patch_file.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct DatasetOptions {
  std::string output;
  std::string split;
  uint64_t first = 0;
  uint64_t count = 0;
  int jobs = 1;
  nvd::train::PatchBuildOptions build;
};

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

enum class Outcome { Pending, Written, Skipped, Failed };

struct Totals {
  nvd::train::PartStageSeconds seconds;
  double write = 0;
  size_t patches = 0;
};

// Whether `path` already holds this seed's finished patches (the writer renames a complete
// .tmp into place, so a file under the final name is whole unless damaged afterwards).
bool alreadyBuilt(const std::string& path, const DatasetOptions& o, uint64_t seed) {
  if (!fs::exists(path)) return false;
  nvd::train::PatchFile file;
  try {
    file = nvd::train::readPatchFile(path);
  } catch (const nvd::Error& e) {
    std::printf("seed %llu: rebuilding, the existing file is unreadable (%s)\n", (unsigned long long)seed, e.what());
    return false;
  }
  if (file.seed != seed || file.resolution != o.build.resolution)
    throw nvd::Error(path + " holds seed " + std::to_string(file.seed) + " at R=" + std::to_string(file.resolution) +
                     ", not seed " + std::to_string(seed) + " at R=" + std::to_string(o.build.resolution) +
                     "; use another output folder");
  return true;
}

void runDataset(const DatasetOptions& o) {
  const nvd::synth::SeedSplit split = nvd::synth::parseSplitName(o.split);
  if (split == nvd::synth::SeedSplit::Test)
    throw nvd::Error("--split test: test seeds (" + std::to_string(nvd::synth::kFirstTestSeed) +
                     " and up) are never used for training or validation");
  nvd::synth::checkSeedRange(o.first, o.count, o.split, false);
  nvd::train::checkPatchBuildOptions(o.build);
  if (o.jobs < 1) throw nvd::Error("--jobs must be at least 1");
  const fs::path folder = fs::path(o.output) / nvd::synth::splitName(split);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) throw nvd::Error(folder.string() + ": cannot create output folder");

  std::vector<Outcome> outcomes(o.count, Outcome::Pending);
  Totals totals;
  std::mutex mutex;  // guards totals, printing and fatal
  std::string fatal;
  std::atomic<uint64_t> next{0};
  std::atomic<bool> stop{false};
  auto worker = [&] {
    for (uint64_t i = next++; i < o.count && !stop; i = next++) {
      const uint64_t seed = o.first + i;
      const std::string path = (folder / (std::to_string(seed) + ".nvdp")).string();
      try {
        if (alreadyBuilt(path, o, seed)) {
          outcomes[i] = Outcome::Skipped;
          std::lock_guard<std::mutex> lock(mutex);
          std::printf("seed %llu: %s exists, skipped\n", (unsigned long long)seed, path.c_str());
          std::fflush(stdout);
          continue;
        }
      } catch (const nvd::Error& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (fatal.empty()) fatal = e.what();
        stop = true;
        return;
      }
      nvd::train::PartPatches part;
      try {
        part = nvd::train::buildPartPatches(seed, o.build);
      } catch (const std::exception& e) {
        outcomes[i] = Outcome::Failed;
        std::lock_guard<std::mutex> lock(mutex);
        std::fprintf(stderr, "nvd dataset: seed %llu skipped: %s\n", (unsigned long long)seed, e.what());
        std::fflush(stderr);
        continue;
      }
      const auto t0 = Clock::now();
      try {
        nvd::train::writePatchFile(path, part.file);
      } catch (const nvd::Error& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (fatal.empty()) fatal = e.what();
        stop = true;
        return;
      }
      const double write = since(t0);
      outcomes[i] = Outcome::Written;
      const auto& s = part.seconds;
      std::lock_guard<std::mutex> lock(mutex);
      totals.seconds.generate += s.generate;
      totals.seconds.ground_truth += s.ground_truth;
      totals.seconds.points += s.points;
      totals.seconds.features += s.features;
      totals.seconds.labels += s.labels;
      totals.seconds.analytic += s.analytic;
      totals.write += write;
      totals.patches += part.file.patches.size();
      std::printf(
          "seed %llu (%s): %zu patches, noise %.4f; generate %.2f s, gt %.2f s, points %.2f s, features %.2f s, "
          "labels %.2f s, analytic %.2f s, write %.2f s\n",
          (unsigned long long)seed, part.family.c_str(), part.file.patches.size(), double(part.file.noise), s.generate,
          s.ground_truth, s.points, s.features, s.labels, s.analytic, write);
      std::fflush(stdout);
    }
  };
  const auto wall0 = Clock::now();
  const int threads = int(std::min<uint64_t>(uint64_t(o.jobs), o.count));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (!fatal.empty()) throw nvd::Error(fatal);

  size_t written = 0, skipped = 0, failed = 0;
  for (Outcome outcome : outcomes) {
    written += outcome == Outcome::Written;
    skipped += outcome == Outcome::Skipped;
    failed += outcome == Outcome::Failed;
  }
  const double n = double(std::max<size_t>(written, 1));
  const auto& s = totals.seconds;
  std::printf(
      "nvd dataset: %zu parts written (%zu patches), %zu already there, %zu failed, in %s; %.1f s wall; per "
      "written part: generate %.2f s, gt %.2f s, points %.2f s, features %.2f s, labels %.2f s, analytic %.2f s, "
      "write %.2f s\n",
      written, totals.patches, skipped, failed, folder.string().c_str(), since(wall0), s.generate / n,
      s.ground_truth / n, s.points / n, s.features / n, s.labels / n, s.analytic / n, totals.write / n);
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto options = std::make_shared<DatasetOptions>();
  auto* cmd = app.add_subcommand(
      "dataset",
      "NVD-Net training patches of synthetic parts: DIR/<split>/<seed>.nvdp, 32^3 patches of the R^3 grid with the\n"
      "UDF of a simulated scan, ground-truth and analytic boundary flags. Seeds: train 0-99999, val 100000-109999;\n"
      "test seeds (110000 and up) are refused. Existing finished files are skipped.");
  cmd->add_option("-o,--output", options->output, "Output folder (DIR/train or DIR/val is created)")->required();
  cmd->add_option("--split", options->split, "train or val; every seed must lie in it")->required();
  cmd->add_option("--first", options->first, "First seed")->required();
  cmd->add_option("--count", options->count, "Number of consecutive seeds")->required();
  cmd->add_option("--resolution", options->build.resolution, "Grid resolution R the patches are cut from")
      ->default_val(256);
  cmd->add_option("--patches-per-part", options->build.patches_per_part, "32^3 patches per part")->default_val(8);
  cmd->add_option("--points", options->build.points, "Poisson-disk points per simulated scan")->default_val(10000);
  cmd->add_option("--max-noise", options->build.max_noise,
                  "Largest Gaussian noise sigma, a fraction of the bbox diagonal (noisy parts: uniform in (0, max])")
      ->default_val(0.015);
  cmd->add_option("--clean-share", options->build.clean_share, "Share of parts without noise")->default_val(0.25);
  cmd->add_option("--noise", options->build.noise,
                  "Every part gets exactly this noise sigma (fraction of the diagonal) instead of the draw above, "
                  "e.g. 0 or 0.01 for evaluation sets")
      ->check(CLI::Range(0.0, 0.1));
  cmd->add_option("-j,--jobs", options->jobs, "Parts built at once (each also uses the TBB threads)")->default_val(1);
  cmd->callback([options] { runDataset(*options); });
});

}  // namespace
