#pragma once
// nvd batch's run: a child per input (--jobs at once), finished outputs skipped, the
// per-input timeout, a stop signal ending the children, and one outcome per input.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/batch_inputs.h"
#include "fit/output/model_json.h"

namespace nvd::cli::batch {

struct RunOptions {
  int jobs = 1;
  double timeout = 0;  // seconds per input; 0: none
  bool quiet = false;
  std::vector<std::string> reconstruct_options;  // given to every child after its -o
};

struct Outcome {
  std::string status = "not run";  // ok | failed | timeout | skipped | interrupted
  std::optional<int> exit_code;
  std::optional<double> seconds;
  std::string message;
  std::optional<fit::ModelSummary> model;
};

struct BatchRun {
  std::vector<Outcome> outcomes;  // one per selected input
  int stop_signal = 0;
  std::string usage_error;  // set when reconstruct rejected the options after --
  double seconds = 0;
};

// Runs every input not yet finished under `outdir` (which has logs/); stops early on a stop
// signal (io::catchStopSignals must be in place) or when reconstruct rejects the options.
BatchRun runBatch(const RunOptions& options, const std::filesystem::path& outdir, const std::vector<BatchInput>& inputs);

// Seconds as the batch prints them: one decimal.
std::string formatSeconds(double s);

}  // namespace nvd::cli::batch
