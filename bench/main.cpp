#include <cstdio>
#include <new>

#include "bench/bench_registry.h"
#include "core/error.h"
#include "core/reuse_freed_memory.h"

namespace nvd::bench {
std::vector<BenchSetup>& benchRegistry() {
  static std::vector<BenchSetup> registry;
  return registry;
}
}  // namespace nvd::bench

int main(int argc, char** argv) {
  // As nvd does: otherwise a runner that allocates its tensors per call (libtorch) page-faults
  // on every call, as often as what else the process allocated (the Vulkan driver's memory)
  // decides, which made libtorch up to 2x slower next to the Vulkan runner (measured).
  nvd::keepFreedMemoryForReuse();
  CLI::App app{"nvd-bench: timings of nvd stages against their baselines (one JSON object per run)"};
  app.require_subcommand(1);
  for (auto& setup : nvd::bench::benchRegistry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const nvd::Error& e) {
    std::fprintf(stderr, "nvd-bench: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "nvd-bench: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nvd-bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
