#pragma once
// The one main of train/'s command-line tools (nvd-train, nvd-pack, nvd-unpack, nvd-parity,
// nvd-torch-unet-bench): a usage error names the tool and its --help, CLI11's exit code;
// any other failure is one line `TOOL: error: ...` and exit code 1, never an uncaught
// exception. Header-only, so the tools that do not link libtorch need nothing more; those that
// do pass torchAwareErrorText (train/torch_device.h) as `describe`, which keeps a libtorch
// error to its first line.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>
#include <new>
#include <string>

namespace nvd::train {

// run: the tool's work after a successful parse (sub-command callbacks run inside the parse);
// returns the exit code. describe: an error's one-line text (default: what()).
inline int runToolMain(CLI::App& app, const std::string& tool, int argc, char** argv, const std::function<int()>& run,
                       const std::function<std::string(const std::exception&)>& describe = nullptr) {
  app.failure_message([tool](const CLI::App*, const CLI::Error& e) {
    return tool + ": usage error: " + std::string(e.what()) + " (see " + tool + " --help)\n";
  });
  try {
    app.parse(argc, argv);
    return run();
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory\n", tool.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool.c_str(), describe ? describe(e).c_str() : e.what());
  }
  return 1;
}

}  // namespace nvd::train
