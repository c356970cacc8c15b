#pragma once
// nvd-bench sub-commands register themselves, like the nvd CLI (cli/command.h): each
// bench/bench_<name>.cpp holds one static Registrar adding its CLI11 sub-command, so adding a
// benchmark touches no shared file. Benchmarks print one JSON object on stdout.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace nvd::bench {

using BenchSetup = std::function<void(CLI::App& app)>;

std::vector<BenchSetup>& benchRegistry();

struct Registrar {
  explicit Registrar(BenchSetup setup) { benchRegistry().push_back(std::move(setup)); }
};

}  // namespace nvd::bench
