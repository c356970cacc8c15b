// nvd batch LIST.txt -o OUTDIR: `nvd reconstruct` over every input of a list, each in its own
// child process (this same executable), so one input's crash or hang cannot take the batch
// down. Resumable (finished outputs are skipped), parallel (--jobs), shardable (--shard i/n,
// for Slurm job arrays and Kubernetes Indexed Jobs: deploy/), with a per-input timeout and a
// summary table + CSV. docs/batch.md is the user's guide; its exit codes are in `nvd --help`.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/batch_inputs.h"
#include "cli/batch_runner.h"
#include "cli/batch_summary.h"
#include "cli/command.h"
#include "core/error.h"
#include "io/stop_signals.h"

namespace {

namespace fs = std::filesystem;
using namespace nvd::cli::batch;

// Exit code when the batch ran to the end but some inputs failed or timed out (0: all ok or
// skipped; 1: the batch itself could not run; 128 + signal: stopped by SIGINT/SIGTERM).
constexpr int kSomeInputsFailed = 2;

struct BatchArguments {
  std::string list, output, shard;
  bool json = false;
  RunOptions run;
};

void checkArguments(const BatchArguments& a) {
  if (a.run.jobs < 1) throw nvd::Error("--jobs " + std::to_string(a.run.jobs) + ": must be at least 1");
  if (!(a.run.timeout >= 0)) throw nvd::Error("--timeout: must be 0 (none) or a positive number of seconds");
  for (const std::string& option : a.run.reconstruct_options) {
    const bool output_option = option == "-o" || option.rfind("--output", 0) == 0 ||
                               (option.size() > 2 && option[0] == '-' && option[1] == 'o');
    if (output_option)
      throw nvd::Error("reconstruct option '" + option +
                       "' after --: nvd batch chooses each input's output folder (OUTDIR/<name>)");
  }
}

fs::path prepareOutputFolder(const std::string& output) {
  const fs::path outdir = fs::absolute(fs::path(output)).lexically_normal();
  std::error_code ec;
  fs::create_directories(outdir / "logs", ec);
  if (ec) throw nvd::Error(output + ": cannot create the output folder: " + ec.message());
  return outdir;
}

void run(const BatchArguments& a) {
  checkArguments(a);
  const Shard shard = parseShard(a.shard);
  std::vector<BatchInput> all = readInputList(a.list);
  assignNames(all);
  const std::vector<BatchInput> inputs = selectShard(all, shard);
  const fs::path outdir = prepareOutputFolder(a.output);
  const fs::path csv = summaryPath(outdir, shard);
  nvd::io::catchStopSignals();
  const BatchRun run = runBatch(a.run, outdir, inputs);
  writeSummaryCsv(csv, inputs, run);
  const std::string totals = totalsLine(run, shard, all.size(), csv);
  if (a.json) printSummaryJson(inputs, run, shard, outdir, csv);
  else printSummaryTable(inputs, run, totals);
  std::fflush(stdout);
  if (!run.usage_error.empty())
    throw nvd::Error("reconstruct rejected the options after --: " + run.usage_error + " (see " +
                     (outdir / "logs").string() + ")");
  if (run.stop_signal) {
    if (!a.run.quiet) std::fprintf(stderr, "nvd batch: stopped by a signal; %s\n", totals.c_str());
    throw CLI::RuntimeError(128 + run.stop_signal);
  }
  const auto counts = statusCounts(run);
  if (counts.at("failed") + counts.at("timeout") > 0) throw CLI::RuntimeError(kSomeInputsFailed);
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<BatchArguments>();
  auto* cmd = app.add_subcommand(
      "batch",
      "Reconstruct every input of a list (one path a line), each in its own process: resumable, --jobs, --shard "
      "i/n, --timeout; writes OUTDIR/<name>/, OUTDIR/logs/<name>.log and OUTDIR/summary.csv (docs/batch.md)");
  cmd->add_option("LIST", args->list,
                  "text file, one input path a line; blank lines and lines starting with # are skipped; relative "
                  "paths are relative to the list's folder")
      ->required();
  cmd->add_option("-o,--output", args->output, "output folder: <name>/ per input, logs/, summary.csv")->required();
  cmd->add_option("-j,--jobs", args->run.jobs, "inputs reconstructed at once")->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "i/n: only the inputs whose 0-based list index % n == i; writes summary-<i>-of-<n>.csv");
  cmd->add_option("--timeout", args->run.timeout, "seconds per input before it is killed and recorded as timeout; 0: none")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->run.quiet, "no progress lines on stderr");
  cmd->add_flag("--json", args->json, "print the summary as one JSON line instead of a table");
  cmd->add_option("RECONSTRUCT_OPTIONS", args->run.reconstruct_options,
                  "after --: options given to every `nvd reconstruct` (not -o), e.g. -- --resolution 128 --no-solid");
  cmd->footer(
      "Exit codes: 0 every input ok or skipped; 1 the batch could not run (bad list or options; one line on stderr); "
      "2 the batch ran but some inputs failed or timed out (see the summary); 130/143 stopped by SIGINT/SIGTERM.");
  cmd->callback([args] { run(*args); });
});

}  // namespace
