// nvd-unpack: writes the .nvdp patch files of training packs (train/patch_pack.h) into
// DIR/train and DIR/val, computing every part's features and analytic flags from its scan
// (train/patch_features.h). Needs no OpenCASCADE, Vulkan or TBB, so the trainer-only build of
// train/gpu/ has it. Existing files are kept (a stopped unpack resumes), and `nvd-train fit`
// rescans train/ every epoch, so a fit may start while the train split is still unpacking.
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "train/tool_main.h"
#include "train/patch_pack.h"

namespace {

namespace fs = std::filesystem;

struct UnpackOptions {
  std::vector<std::string> packs;
  std::string out, split = "all";
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  bool require_identical = false;
};

struct Tally {
  int64_t parts = 0, patches = 0, identical = 0, kept = 0;
};

void runUnpack(const UnpackOptions& o) {
  if (o.split != "all" && o.split != "train" && o.split != "val")
    throw nvd::Error("--split must be all, train or val, got " + o.split);
  if (o.jobs < 1) throw nvd::Error("--jobs must be at least 1");
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<uint8_t>> records;
  std::vector<std::string> sources;
  for (const std::string& pack : o.packs)
    for (std::vector<uint8_t>& record : nvd::train::readPackRecords(pack)) {
      records.push_back(std::move(record));
      sources.push_back(pack);
    }
  for (const char* name : {"train", "val"}) {
    std::error_code error;
    fs::create_directories(fs::path(o.out) / name, error);
    if (!fs::is_directory(fs::path(o.out) / name)) throw nvd::Error("cannot create " + o.out + "/" + name);
  }
  Tally tally;
  std::mutex mutex;  // guards tally, fatal and printing
  std::string fatal;
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t r = next++; r < records.size(); r = next++) {
      try {
        const nvd::train::PackedPart part = nvd::train::decodePackRecord(records[r], sources[r]);
        if ((o.split == "train" && part.validation) || (o.split == "val" && !part.validation)) continue;
        const fs::path path =
            fs::path(o.out) / (part.validation ? "val" : "train") / (std::to_string(part.seed) + ".nvdp");
        if (fs::exists(path)) {
          std::lock_guard<std::mutex> lock(mutex);
          ++tally.kept;
          continue;
        }
        const nvd::train::PatchFile file = nvd::train::unpackPart(part);
        const bool identical = nvd::train::featureChecksum(file) == part.feature_checksum;
        if (o.require_identical && !identical)
          throw nvd::Error("seed " + std::to_string(part.seed) + ": the rebuilt features differ from the packed part's");
        nvd::train::writePatchFile(path.string(), file);
        std::lock_guard<std::mutex> lock(mutex);
        ++tally.parts;
        tally.patches += int64_t(file.patches.size());
        tally.identical += identical;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (fatal.empty()) fatal = e.what();
        next = records.size();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < o.jobs; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (!fatal.empty()) throw nvd::Error(fatal);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "nvd-unpack: %lld parts written (%lld patches) into %s in %.1f s with %d jobs, %lld already there; features "
      "identical to the packed parts' in %lld of %lld\n",
      (long long)tally.parts, (long long)tally.patches, o.out.c_str(), seconds, o.jobs, (long long)tally.kept,
      (long long)tally.identical, (long long)tally.parts);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvd-unpack: the .nvdp patch files of nvd-pack's training packs"};
  UnpackOptions o;
  app.add_option("--pack", o.packs, "pack file(s) (.nvdz)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", o.out, "data folder: train/ and val/ are written into it")->required();
  app.add_option("--split", o.split, "all, train or val: which parts to write")->capture_default_str();
  app.add_option("-j,--jobs", o.jobs, "parts computed at once")->capture_default_str();
  app.add_flag("--require-identical", o.require_identical,
               "fail when a rebuilt part's features differ from those nvd-pack packed (same build)");
  return nvd::train::runToolMain(app, "nvd-unpack", argc, argv, [&] {
    runUnpack(o);
    return 0;
  });
}
