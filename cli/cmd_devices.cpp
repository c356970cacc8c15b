#include <algorithm>
#include <cstdio>

#include "cli/command.h"
#include "engine/context.h"
#include "pipeline/run_reconstruction.h"

namespace {
nvd::cli::Registrar registrar([](CLI::App& app) {
  auto* cmd = app.add_subcommand("devices", "List the Vulkan devices nvd can run on");
  cmd->callback([] {
    auto devices = nvd::gpu::listDevices();
    // max-R: the largest --resolution the device runs (pipeline::largestResolution).
    std::printf("%-3s %-40s %-10s %-9s %-12s %-6s %s\n", "#", "name", "type", "subgroup", "max-binding", "max-R",
                "driver");
    for (const auto& d : devices)
      std::printf("%-3d %-40s %-10s %-9u %-12s %-6d %s\n", d.index, d.name.c_str(), d.type.c_str(), d.subgroup_size,
                  (std::to_string(d.max_storage_buffer_range >> 20) + " MiB").c_str(),
                  std::min(nvd::pipeline::largestResolution(d), nvd::pipeline::kMaxResolution), d.driver.c_str());
    std::printf("choose one with --device N or NVD_DEVICE=N (default: discrete > integrated > CPU)\n");
  });
});
}  // namespace
