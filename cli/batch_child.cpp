#include "cli/batch_child.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.h"

extern char** environ;

namespace nvd::cli::batch {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// The running executable; /proc/self/exe also works after the file was replaced by a rebuild.
std::string executablePath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("nvd") : p.string();
}

// Own process group (so a timeout kills everything the child started, and a terminal's
// Ctrl-C reaches only the batch, which stops children itself), default signal handling,
// stdin from /dev/null, stdout and stderr to the log.
pid_t spawn(const std::vector<std::string>& args, int log_fd) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t none, defaults;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, "/proc/self/exe", &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw nvd::Error(args[0] + ": cannot start reconstruct: " + std::strerror(error));
  return pid;
}

}  // namespace

ChildProcess::ChildProcess(const BatchInput& input, const fs::path& outdir, const std::vector<std::string>& options) {
  const fs::path log = logPath(outdir, input.name);
  std::vector<std::string> args{executablePath(), "reconstruct", input.path.string(), "-o",
                                (outdir / input.name).string()};
  args.insert(args.end(), options.begin(), options.end());
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw nvd::Error(log.string() + ": cannot be written: " + std::strerror(errno));
  std::string header = "#";  // how to rerun this input by hand
  for (const auto& arg : args) header += " " + arg;
  header += "\n";
  (void)!::write(fd, header.data(), header.size());
  try {
    pid_ = spawn(args, fd);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  start_ = Clock::now();
}

double ChildProcess::seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void ChildProcess::kill() const {
  if (::kill(-pid_, SIGKILL) != 0) ::kill(pid_, SIGKILL);
}

std::optional<int> ChildProcess::poll(bool block) const {
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, block ? 0 : WNOHANG);
  if (r == pid_) return status;
  // Not ours to wait for any more (cannot happen for our own children): report a plain end,
  // and the runner then trusts only a finished model.json.
  if (r < 0 && errno != EINTR) return 0;
  return std::nullopt;
}

std::string describeWaitStatus(int status) {
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));
    return std::string("killed by signal ") + (name ? std::string("SIG") + name : std::to_string(WTERMSIG(status)));
  }
  return "exit code " + std::to_string(WEXITSTATUS(status));
}

int exitCodeOf(int status) { return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status); }

// The child's one-line reason: its last "nvd: error:" line, else (a command-line error from
// CLI11, a crash) its last line that says something; the first line is the batch's own
// "# command" header.
std::string failureReason(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last, error;
  std::getline(in, line);
  while (std::getline(in, line)) {
    line = trimBlanks(line);
    if (line.empty() || line == "Run with --help for more information.") continue;
    last = line;
    if (line.rfind("nvd: error:", 0) == 0) error = line.substr(std::strlen("nvd: error:") + 1);
  }
  return error.empty() ? last : error;
}

}  // namespace nvd::cli::batch
