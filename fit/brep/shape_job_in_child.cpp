#include "fit/brep/shape_job_in_child.h"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include "core/number_text.h"

namespace nvd::fit {

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(Clock::time_point t, double seconds) {
  return t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// Child exit codes.
constexpr int kWritten = 0, kNoResult = 1, kRaised = 2, kOrphan = 3;

[[noreturn]] void runChild(const ShapeJob& job, const std::string& path, int progress_fd, pid_t parent) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(kOrphan);
  int code = kNoResult;
  try {
    const std::optional<TopoDS_Shape> shape = job([&](char unit) { (void)!write(progress_fd, &unit, 1); });
    if (shape) code = BRepTools::Write(*shape, path.c_str()) ? kWritten : kNoResult;
  } catch (...) {
    code = kRaised;
  }
  _exit(code);
}

// Appends the progress bytes waiting in the pipe (non-blocking); how many there were.
size_t drain(int fd, std::string& units) {
  const size_t before = units.size();
  char buffer[256];
  for (ssize_t got; (got = read(fd, buffer, sizeof buffer)) > 0;) units.append(buffer, size_t(got));
  return units.size() - before;
}

}  // namespace

ShapeJobResult runShapeJobInChild(const ShapeJob& job, double unit_seconds, double total_seconds) {
  ShapeJobResult result;
  const int fd = memfd_create("nvd-shape-job", 0);
  if (fd < 0) return result.why = "no memory file", result;
  int progress[2];
  if (pipe2(progress, O_NONBLOCK | O_CLOEXEC) != 0) {
    close(fd);
    return result.why = "no pipe", result;
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    close(fd);
    close(progress[0]);
    close(progress[1]);
    return result.why = "fork failed", result;
  }
  if (child == 0) {
    close(progress[0]);
    runChild(job, path, progress[1], parent);
  }
  close(progress[1]);
  const auto start = Clock::now();
  const auto total_deadline = after(start, total_seconds);
  auto unit_deadline = after(start, unit_seconds);
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(child, &status, WNOHANG);
    const size_t units = drain(progress[0], result.units);
    const auto now = Clock::now();
    if (units > 0) unit_deadline = after(now, unit_seconds);
    if (r == child) break;
    if (r < 0 || now > total_deadline || now > unit_deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      close(fd);
      close(progress[0]);
      result.timed_out = r >= 0;
      result.why = r < 0                   ? "was lost (waitpid failed)"
                   : now > total_deadline ? "did not finish within " + numberText(total_seconds) + " s"
                                          : "did not finish a step within " + numberText(unit_seconds) + " s";
      return result;
    }
    pollfd wait_for{progress[0], POLLIN, 0};
    poll(&wait_for, 1, 5);
  }
  drain(progress[0], result.units);
  close(progress[0]);
  if (WIFEXITED(status) && WEXITSTATUS(status) == kWritten) {
    TopoDS_Shape read;
    BRep_Builder builder;
    if (BRepTools::Read(read, path.c_str(), builder) && !read.IsNull()) result.shape = read;
    else result.why = "its result did not read back";
  } else if (WIFSIGNALED(status)) {
    result.why = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  } else {
    result.why = WEXITSTATUS(status) == kRaised ? "raised an exception" : "could not write its result";
  }
  close(fd);
  return result;
}

}  // namespace nvd::fit
