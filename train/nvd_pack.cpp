// nvd-pack: builds the patches of a seed range like `nvd dataset` and appends them to a training
// pack (train/patch_pack.h) instead of writing .nvdp files, until the pack reaches --max-mib.
// The pack carries a corpus to a machine without OpenCASCADE (train/gpu/), where nvd-unpack
// writes the .nvdp files again. Records go in seed order whatever --jobs, so the same command
// gives the same pack; seeds already in the pack are skipped, so a stopped run resumes.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "core/error.h"
#include "train/tool_main.h"
#include "synth/seed_split.h"
#include "train/build_patches.h"
#include "train/patch_pack.h"

namespace {

struct PackOptions {
  std::string out, split;
  uint64_t first = 0, count = 0;
  double max_mib = 60.0;
  int jobs = 1;
  nvd::train::PatchBuildOptions build;
};

// One seed's outcome: its record, or none when the seed yields no part.
struct Built {
  std::optional<std::vector<uint8_t>> record;
  nvd::train::PackedPart part;
  std::string family;
};

void runPack(const PackOptions& o) {
  const nvd::synth::SeedSplit split = nvd::synth::parseSplitName(o.split);
  if (split == nvd::synth::SeedSplit::Test) throw nvd::Error("--split test: test seeds are never packed");
  nvd::synth::checkSeedRange(o.first, o.count, o.split, false);
  nvd::train::checkPatchBuildOptions(o.build);
  if (o.jobs < 1) throw nvd::Error("--jobs must be at least 1");
  if (!(o.max_mib > 0.0)) throw nvd::Error("--max-mib must be positive");
  const bool validation = split == nvd::synth::SeedSplit::Validation;
  const uint64_t max_bytes = uint64_t(o.max_mib * 1024.0 * 1024.0);
  nvd::train::PackWriter writer(o.out);
  // A copy: the writer's list grows while the workers look seeds up.
  const std::set<uint64_t> present(writer.seeds(validation).begin(), writer.seeds(validation).end());
  const size_t present_before = present.size();

  std::mutex mutex;  // guards built, next_to_write, full, fatal and the writer
  std::map<uint64_t, Built> built;
  uint64_t next_to_write = 0, written = 0, patches = 0;
  bool full = false;
  std::string fatal;
  std::atomic<uint64_t> next{0};
  // Appends the finished records that come next in seed order; stops at the first that does
  // not fit, so which seeds a pack holds does not depend on the threads' timing.
  auto flushInOrder = [&] {
    for (auto it = built.find(next_to_write); !full && it != built.end(); it = built.find(next_to_write)) {
      if (it->second.record) {
        if (writer.bytes() + it->second.record->size() > max_bytes) {
          full = true;
          break;
        }
        writer.append(*it->second.record, it->second.part);
        ++written;
        patches += it->second.part.origins.size();
        std::printf("seed %llu (%s): %zu patches, record %zu bytes, pack %.2f MiB\n",
                    (unsigned long long)it->second.part.seed, it->second.family.c_str(),
                    it->second.part.origins.size(), it->second.record->size(), double(writer.bytes()) / 1048576.0);
        std::fflush(stdout);
      }
      built.erase(it);
      ++next_to_write;
    }
  };
  auto worker = [&] {
    for (uint64_t i = next++; i < o.count; i = next++) {
      const uint64_t seed = o.first + i;
      Built result;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (full || !fatal.empty()) return;
      }
      if (!present.count(seed)) {
        try {
          nvd::train::PartPatches part = nvd::train::buildPartPatches(seed, o.build);
          result.part = nvd::train::packedPartOf(part.file, part.cloud.points, validation);
          result.record = nvd::train::PackWriter::encode(result.part);
          result.family = part.family;
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mutex);
          std::fprintf(stderr, "nvd-pack: seed %llu skipped: %s\n", (unsigned long long)seed, e.what());
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      built.emplace(i, std::move(result));
      try {
        flushInOrder();
      } catch (const nvd::Error& e) {
        if (fatal.empty()) fatal = e.what();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(o.jobs, int(std::max<uint64_t>(o.count, 1))); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (!fatal.empty()) throw nvd::Error(fatal);
  std::printf("nvd-pack: %llu %s parts added (%llu patches), %zu were there; %s now %.2f MiB%s\n",
              (unsigned long long)written, nvd::synth::splitName(split), (unsigned long long)patches, present_before,
              o.out.c_str(), double(writer.bytes()) / 1048576.0,
              full ? " (full: --max-mib reached, later seeds left out)" : "");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvd-pack: the patches of synthetic parts as a compact training pack (train/patch_pack.h)"};
  PackOptions o;
  app.add_option("--out", o.out, "pack file to create or append to (.nvdz)")->required();
  app.add_option("--split", o.split, "train or val; every seed must lie in it")->required();
  app.add_option("--first", o.first, "first seed")->required();
  app.add_option("--count", o.count, "number of consecutive seeds (at most; the pack may fill first)")->required();
  app.add_option("--max-mib", o.max_mib, "stop before the pack file passes this size")->capture_default_str();
  app.add_option("--patches-per-part", o.build.patches_per_part, "32^3 patches per part")->capture_default_str();
  app.add_option("--resolution", o.build.resolution, "grid resolution R")->capture_default_str();
  app.add_option("-j,--jobs", o.jobs, "parts built at once")->capture_default_str();
  return nvd::train::runToolMain(app, "nvd-pack", argc, argv, [&] {
    runPack(o);
    return 0;
  });
}
