#include "cli/batch_runner.h"

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli/batch_child.h"
#include "cli/progress_display.h"
#include "core/error.h"
#include "io/atomic_output_folder.h"
#include "io/stop_signals.h"

namespace nvd::cli::batch {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// CLI11 reports command-line errors with codes 100..127; a child exiting with one means the
// reconstruct options after `--` are wrong, which would fail every other input the same way.
constexpr int kFirstUsageExitCode = 100;
constexpr int kLastUsageExitCode = 127;

// The outcome of a child that ended by itself: ok only with exit 0 and a finished model.json
// for this input.
Outcome finishedOutcome(const BatchInput& input, const fs::path& outdir, int status, double seconds) {
  Outcome o;
  o.exit_code = exitCodeOf(status);
  o.seconds = seconds;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    o.model = fit::readFinishedModel((outdir / input.name / "model.json").string());
    if (o.model) {
      o.status = "ok";
      return o;
    }
    o.message = "exit code 0 but no finished model.json";
  } else {
    o.message = WIFSIGNALED(status) ? describeWaitStatus(status)
                                    : failureReason(ChildProcess::logPath(outdir, input.name));
  }
  o.status = "failed";
  io::removePartialFolders(outdir, input.name);
  return o;
}

std::string progressDetail(const Outcome& o) {
  if (o.status == "ok" || o.status == "skipped") {
    std::string s = std::to_string(o.model->surfaces) + " surfaces, " + std::to_string(o.model->curves) + " curves, " +
                    std::to_string(o.model->vertices) + " vertices";
    if (o.model->solid_valid) s += *o.model->solid_valid ? ", valid solid" : ", no valid solid";
    return s;
  }
  return o.message;
}

class BatchRunner {
 public:
  BatchRunner(const RunOptions& a, const fs::path& outdir, const std::vector<BatchInput>& inputs)
      : a_(a), outdir_(outdir), inputs_(inputs), live_(nvd::cli::liveLineWanted(a.quiet)) {
    run_.outcomes.resize(inputs.size());
  }

  BatchRun run() {
    const auto t0 = Clock::now();
    live_.begin(countsLabel());
    std::vector<size_t> todo;
    for (size_t i = 0; i < inputs_.size(); ++i) {
      if (skipFinished(i)) continue;
      io::removePartialFolders(outdir_, inputs_[i].name);
      todo.push_back(i);
    }
    size_t next = 0;
    while (true) {
      if (io::caughtStopSignal()) {
        stopAll();
        break;
      }
      while (running_.size() < size_t(a_.jobs) && next < todo.size() && run_.usage_error.empty())
        start(todo[next++]);
      if (running_.empty() && (next == todo.size() || !run_.usage_error.empty())) break;
      reapEnded();
      killTimedOut();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    live_.end();
    if (!run_.stop_signal) run_.stop_signal = io::caughtStopSignal();  // arrived as the last child ended
    run_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return std::move(run_);
  }

 private:
  struct Running {
    size_t input;
    ChildProcess child;
    bool timed_out = false;
  };

  bool skipFinished(size_t i) {
    auto model = fit::readFinishedModel((outdir_ / inputs_[i].name / "model.json").string());
    // A result of another input under the same name (the list changed) is redone.
    if (!model || (!model->input.empty() && model->input != inputs_[i].path.string())) return false;
    Outcome& o = run_.outcomes[i];
    o.status = "skipped";
    o.model = std::move(model);
    report(i);
    return true;
  }

  // An input whose child cannot be started (its log cannot be written, no processes left) fails
  // alone; the batch goes on with the others.
  void start(size_t i) {
    try {
      running_.push_back({i, ChildProcess(inputs_[i], outdir_, a_.reconstruct_options)});
    } catch (const nvd::Error& e) {
      run_.outcomes[i].status = "failed";
      run_.outcomes[i].message = e.what();
      report(i);
    }
  }

  void reapEnded() {
    for (auto it = running_.begin(); it != running_.end();) {
      const std::optional<int> status = it->child.poll(false);
      if (!status) {
        ++it;
        continue;
      }
      if (it->timed_out) {
        Outcome& o = run_.outcomes[it->input];
        o.status = "timeout";
        o.exit_code = exitCodeOf(*status);
        o.seconds = it->child.seconds();
        o.message = "timed out after " + formatSeconds(a_.timeout) + " s";
        io::removePartialFolders(outdir_, inputs_[it->input].name);
      } else {
        run_.outcomes[it->input] = finishedOutcome(inputs_[it->input], outdir_, *status, it->child.seconds());
        const int code = *run_.outcomes[it->input].exit_code;
        if (WIFEXITED(*status) && code >= kFirstUsageExitCode && code <= kLastUsageExitCode && run_.usage_error.empty())
          run_.usage_error = run_.outcomes[it->input].message;
      }
      report(it->input);
      it = running_.erase(it);
    }
  }

  void killTimedOut() {
    if (a_.timeout <= 0) return;
    for (Running& r : running_)
      if (!r.timed_out && r.child.seconds() > a_.timeout) {
        r.child.kill();
        r.timed_out = true;
      }
  }

  void stopAll() {
    run_.stop_signal = io::caughtStopSignal();
    for (Running& r : running_) r.child.kill();
    for (Running& r : running_) {
      const std::optional<int> status = r.child.poll(true);
      Outcome& o = run_.outcomes[r.input];
      o.status = "interrupted";
      if (status) o.exit_code = exitCodeOf(*status);
      o.seconds = r.child.seconds();
      o.message = std::string("batch stopped by ") + (run_.stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
      io::removePartialFolders(outdir_, inputs_[r.input].name);
    }
    running_.clear();
  }

  void report(size_t i) {
    if (a_.quiet) return;
    ++reported_;
    const Outcome& o = run_.outcomes[i];
    std::string timing = o.seconds ? " " + formatSeconds(*o.seconds) + " s" : "";
    live_.print("nvd batch: [" + std::to_string(reported_) + "/" + std::to_string(inputs_.size()) + "] " +
                inputs_[i].name + ": " + o.status + timing + "  " + progressDetail(o));
    if (o.status == "ok" || o.status == "skipped") ++succeeded_;
    else ++failed_;
    live_.relabel(countsLabel());
  }

  // The whole batch's live line on a terminal (the clock is the batch's).
  std::string countsLabel() const {
    return "nvd batch: " + std::to_string(reported_) + "/" + std::to_string(inputs_.size()) + " done, " +
           std::to_string(succeeded_) + " ok, " + std::to_string(failed_) + " failed";
  }

  const RunOptions& a_;
  fs::path outdir_;
  const std::vector<BatchInput>& inputs_;
  BatchRun run_;
  std::vector<Running> running_;
  size_t reported_ = 0;
  size_t succeeded_ = 0, failed_ = 0;  // ok or skipped; anything else reported
  nvd::cli::LiveLine live_;
};

}  // namespace

BatchRun runBatch(const RunOptions& options, const fs::path& outdir, const std::vector<BatchInput>& inputs) {
  return BatchRunner(options, outdir, inputs).run();
}

std::string formatSeconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", s);
  return buffer;
}

}  // namespace nvd::cli::batch
