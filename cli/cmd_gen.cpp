// `nvd gen`: writes a slice of the synthetic corpus (synth/README.md): <seed>.step,
// <seed>.brep and index.json in the output folder.
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <time.h>
#include <vector>

#include "cli/command.h"
#include "core/error.h"
#include "synth/generate_part.h"
#include "synth/part_export.h"
#include "synth/seed_split.h"

namespace {

using namespace nvd::synth;

struct GenOptions {
  uint64_t seed = 0;
  uint64_t count = 1;
  std::string output;
  std::string split;
  bool allowMixedSplits = false;
  int jobs = 1;
  bool noStep = false;
};

// CPU time of the calling thread: the wall clock says little on a shared machine.
double threadCpuMilliseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

nlohmann::json describe(const GeneratedPart& part) {
  nlohmann::json histogram = nlohmann::json::object();
  for (int k = 0; k < kFaceKindCount; ++k) histogram[faceKindName(FaceKind(k))] = part.summary.faceKinds[size_t(k)];
  const std::string stem = std::to_string(part.seed);
  return {{"seed", part.seed},
          {"split", splitName(splitOfSeed(part.seed))},
          {"family", part.family},
          {"faces", part.summary.faces},
          {"face_types", histogram},
          {"valid", part.summary.acceptable()},
          {"solids", part.summary.solids},
          {"volume", part.summary.volume},
          {"attempts", part.attempts},
          {"features_kept", part.keptFeatures},
          {"features_dropped", part.droppedFeatures},
          {"brep", stem + ".brep"},
          {"step", stem + ".step"}};
}

// The STEP writer reports transfer statistics for every file through OCC's messenger; the
// corpus needs only its failures.
void quietOpenCascadeMessages() {
  const Message_SequenceOfPrinters& printers = Message::DefaultMessenger()->Printers();
  for (int i = 1; i <= printers.Length(); ++i) printers.Value(i)->SetTraceLevel(Message_Fail);
}

void runGen(const GenOptions& o) {
  checkSeedRange(o.seed, o.count, o.split, o.allowMixedSplits);
  quietOpenCascadeMessages();
  if (o.jobs < 1) throw nvd::Error("--jobs must be at least 1");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec || !fs::is_directory(o.output)) throw nvd::Error(o.output + ": cannot create output folder");

  std::vector<nlohmann::json> entries(o.count);
  std::vector<double> milliseconds(o.count, 0.0);
  std::atomic<uint64_t> next{0};
  std::mutex errorMutex;
  std::string firstIoError;
  auto worker = [&] {
    for (uint64_t i = next++; i < o.count; i = next++) {
      const uint64_t seed = o.seed + i;
      const double start = threadCpuMilliseconds();
      try {
        const GeneratedPart part = generatePart(seed);
        milliseconds[i] = threadCpuMilliseconds() - start;
        const fs::path stem = fs::path(o.output) / std::to_string(seed);
        writeBrep(part.shape, stem.string() + ".brep");
        if (!o.noStep) writeStepAP214(part.shape, stem.string() + ".step");
        entries[i] = describe(part);
        if (o.noStep) entries[i].erase("step");
      } catch (const nvd::Error& e) {
        const std::string message = e.what();
        const bool writeFailure = message.rfind("synthetic part seed", 0) != 0;
        if (writeFailure) {
          std::lock_guard<std::mutex> lock(errorMutex);
          if (firstIoError.empty()) firstIoError = message;
        }
        entries[i] = {{"seed", seed}, {"split", splitName(splitOfSeed(seed))},
                      {"family", familyName(familyOfSeed(seed))}, {"valid", false}, {"error", message}};
      }
    }
  };
  const int threads = int(std::min<uint64_t>(uint64_t(o.jobs), o.count));
  const auto wallStart = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  if (!firstIoError.empty()) throw nvd::Error(firstIoError);

  nlohmann::json index = {{"generator", "nvd gen (synth/README.md)"},
                          {"first_seed", o.seed},
                          {"count", o.count},
                          {"parts", entries}};
  const std::string indexPath = (fs::path(o.output) / "index.json").string();
  std::ofstream file(indexPath);
  if (!file) throw nvd::Error(indexPath + ": cannot open for writing");
  file << index.dump(2) << "\n";
  if (!file) throw nvd::Error(indexPath + ": write failed");

  uint64_t failed = 0;
  int minFaces = std::numeric_limits<int>::max(), maxFaces = 0;
  double faceSum = 0, generationMs = 0;
  for (uint64_t i = 0; i < o.count; ++i) {
    if (!entries[i].value("valid", false)) {
      ++failed;
      std::fprintf(stderr, "nvd gen: %s\n", entries[i]["error"].get<std::string>().c_str());
      continue;
    }
    const int faces = entries[i]["faces"].get<int>();
    minFaces = std::min(minFaces, faces);
    maxFaces = std::max(maxFaces, faces);
    faceSum += faces;
    generationMs += milliseconds[i];
  }
  const uint64_t good = o.count - failed;
  std::printf("nvd gen: %llu parts (%llu failed) in %s; %.1f s wall, %.1f ms CPU per part to generate; faces %d..%d, mean %.1f\n",
              (unsigned long long)good, (unsigned long long)failed, o.output.c_str(), wall,
              good ? generationMs / double(good) : 0.0, good ? minFaces : 0, maxFaces, good ? faceSum / double(good) : 0.0);
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto options = std::make_shared<GenOptions>();
  auto* cmd = app.add_subcommand(
      "gen",
      "Generate synthetic mechanical parts: DIR/<seed>.step (AP214), DIR/<seed>.brep, DIR/index.json.\n"
      "Seed splits: train 0-99999, val 100000-109999, test 110000 and up; a range may not cross splits.");
  cmd->add_option("--seed", options->seed, "First seed")->required();
  cmd->add_option("--count", options->count, "Number of consecutive seeds")->default_val(1);
  cmd->add_option("-o,--output", options->output, "Output folder (created if missing)")->required();
  cmd->add_option("--split", options->split, "Require every seed to be in this split: train, val or test");
  cmd->add_flag("--allow-mixed-splits", options->allowMixedSplits, "Allow a seed range that crosses splits");
  cmd->add_option("-j,--jobs", options->jobs, "Worker threads")->default_val(1);
  cmd->add_flag("--no-step", options->noStep, "Write only .brep (faster)");
  cmd->callback([options] { runGen(*options); });
});

}  // namespace
