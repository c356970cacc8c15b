#include <cstdio>

#include "cli/command.h"
#include "grid/device_limits.h"

namespace {
nvd::cli::Registrar registrar([](CLI::App& app) {
  auto* cmd = app.add_subcommand("devices", "List the Vulkan devices nvd can run on");
  cmd->callback([] { nvd::grid::printDeviceTable(stdout); });
});
}  // namespace
