#include <cstdio>
#include <cstdlib>
#include <string>
#include <new>
#include <memory>

#include <tbb/global_control.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/reuse_freed_memory.h"

namespace nvd::cli {
std::vector<CommandSetup>& commandRegistry() {
  static std::vector<CommandSetup> registry;
  return registry;
}
}  // namespace nvd::cli

int main(int argc, char** argv) {
  nvd::keepFreedMemoryForReuse();
  CLI::App app{"nvd: point cloud / mesh / distance field to B-Rep CAD (Split-and-Fit)"};
  app.require_subcommand(1);
  app.fallthrough();
  app.footer(
      "Exit codes, every sub-command: 0 success; 1 error (one line on stderr, `nvd: error: ...`, naming the input "
      "and the problem); 100-127 command-line usage error (CLI11's codes, e.g. 105 invalid value, 106 missing "
      "argument, 109 unexpected argument). nvd batch also: 2 when it ran but some inputs failed or timed out; "
      "128 + signal (130 SIGINT, 143 SIGTERM) when stopped by a signal. Environment: NVD_THREADS=N caps the CPU "
      "worker threads (TBB; default: all cores; the outputs do not depend on N); LP_NUM_THREADS=N the "
      "lavapipe (CPU Vulkan) threads; NVD_DEVICE as --device; NVD_DEVICE_MEMORY_BUDGET=SIZE (e.g. 2G) caps the "
      "device memory the engine allocates; NVD_HOST_MEMORY_LIMIT=SIZE caps what the UDF may take of host memory.");
  // The device choice is read by every GPU stage through NVD_DEVICE, so the flag only
  // has to set it, before any sub-command runs.
  app.add_option_function<int>(
         "--device", [](const int& index) { setenv("NVD_DEVICE", std::to_string(index).c_str(), 1); },
         "Vulkan device index (see `nvd devices`); default: discrete > integrated > CPU")
      ->envname("NVD_DEVICE");
  // One cap for every TBB loop of every sub-command, held for the whole run (a global_control
  // applies only while it lives). Outputs do not depend on it; it is there for shared machines
  // and for checking exactly that.
  std::unique_ptr<tbb::global_control> thread_cap;
  if (const char* threads = std::getenv("NVD_THREADS"); threads && *threads) {
    char* end = nullptr;
    const long n = std::strtol(threads, &end, 10);
    if (*end != '\0' || n < 1 || n > 4096) {
      std::fprintf(stderr, "nvd: error: NVD_THREADS=%s: expected a whole number of threads from 1 to 4096\n", threads);
      return 1;
    }
    thread_cap = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(n));
  }
  for (auto& setup : nvd::cli::commandRegistry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const nvd::Error& e) {
    std::fprintf(stderr, "nvd: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "nvd: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nvd: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
