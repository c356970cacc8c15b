#pragma once
// One input's `nvd reconstruct`, run as a child process of the batch (this same executable),
// so one input's crash or hang cannot take the batch down; and how its end reads.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/batch_inputs.h"

namespace nvd::cli::batch {

class ChildProcess {
 public:
  // Starts `nvd reconstruct INPUT -o OUTDIR/<name> OPTIONS...`, its output in the input's log.
  ChildProcess(const BatchInput& input, const std::filesystem::path& outdir, const std::vector<std::string>& options);

  double seconds() const;

  // Kills the child's whole process group (anything it started goes too).
  void kill() const;

  // The wait status once the child has ended; nothing while it runs.
  std::optional<int> poll(bool block) const;

  static std::filesystem::path logPath(const std::filesystem::path& outdir, const std::string& name) {
    return outdir / "logs" / (name + ".log");
  }

 private:
  pid_t pid_ = -1;
  std::chrono::steady_clock::time_point start_;
};

// "killed by signal SIGSEGV", "exit code 3".
std::string describeWaitStatus(int status);

// The shell's way: 128 + signal for a killed child, else its exit code.
int exitCodeOf(int status);

// The child's one-line reason for failing, from its log.
std::string failureReason(const std::filesystem::path& log);

}  // namespace nvd::cli::batch
