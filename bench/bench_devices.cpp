// nvd-bench devices: the table `nvd devices` prints (grid/device_limits.h), for binaries built
// without the nvd CLI (the GPU kit, bench/gpu/README.md). Not JSON: it is the same table.
#include <cstdio>

#include "bench/bench_registry.h"
#include "grid/device_limits.h"

namespace nvd::bench {
namespace {
const Registrar devices_bench([](CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices, as `nvd devices` does");
  cmd->callback([] { grid::printDeviceTable(stdout); });
});
}  // namespace
}  // namespace nvd::bench
