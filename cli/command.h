#pragma once
// Sub-commands register themselves: each cli/cmd_*.cpp holds one static Registrar that adds
// its CLI11 sub-command, so adding a command touches no shared file.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace nvd::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

std::vector<CommandSetup>& commandRegistry();

struct Registrar {
  explicit Registrar(CommandSetup setup) { commandRegistry().push_back(std::move(setup)); }
};

}  // namespace nvd::cli
