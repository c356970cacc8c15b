#include <cstdio>

#include "cli/command.h"

namespace {
nvd::cli::Registrar registrar([](CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the nvd version");
  cmd->callback([] { std::printf("nvd 0.1.0\n"); });
});
}  // namespace
