#include "fit/unify_faces.h"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "core/number_text.h"
#include "fit/step_round_trip.h"

namespace nvd::fit {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

std::optional<TopoDS_Shape> unifyFacesWithTimeLimit(const TopoDS_Shape& shape, double seconds, std::string& why,
                                                    bool via_step) {
  // The result travels through an anonymous memory file, so a killed run leaves nothing in
  // /tmp; the child dies with its parent.
  const int fd = memfd_create("nvd-unify", 0);
  if (fd < 0) return why = "no memory file", std::nullopt;
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) {
    close(fd);
    return why = "fork failed", std::nullopt;
  }
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(3);
    int code = 1;
    try {
      TopoDS_Shape input = shape;
      if (via_step) {
        const std::optional<TopoDS_Shape> read = stepRoundTrip(shape);
        if (!read) _exit(1);
        input = *read;
      }
      ShapeUpgrade_UnifySameDomain unify(input, Standard_True, Standard_True, Standard_False);
      unify.Build();
      code = BRepTools::Write(unify.Shape(), path.c_str()) ? 0 : 1;
    } catch (...) {
      code = 2;
    }
    _exit(code);
  }
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  int status = 0;
  bool done = false;
  while (!done) {
    const pid_t r = waitpid(child, &status, WNOHANG);
    if (r == child) {
      done = true;
    } else if (r < 0 || Clock::now() > deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      close(fd);
      return why = "did not finish within " + numberText(seconds) + " s", std::nullopt;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  std::optional<TopoDS_Shape> out;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    TopoDS_Shape read;
    BRep_Builder builder;
    if (BRepTools::Read(read, path.c_str(), builder) && !read.IsNull()) out = read;
    else why = "its result did not read back";
  } else if (WIFSIGNALED(status)) {
    why = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  } else {
    why = WEXITSTATUS(status) == 2 ? "raised an exception" : "could not write its result";
  }
  close(fd);
  return out;
}

}  // namespace nvd::fit
