#include <cstdio>
#include <new>

#include "bench/bench_registry.h"
#include "core/error.h"

namespace nvd::bench {
std::vector<BenchSetup>& benchRegistry() {
  static std::vector<BenchSetup> registry;
  return registry;
}
}  // namespace nvd::bench

int main(int argc, char** argv) {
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
