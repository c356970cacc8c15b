#include "pipeline/shipped_weights.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "core/error.h"

namespace nvd::pipeline {

std::string findShippedWeights() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("NVD_WEIGHTS"); env && *env) {
    if (!fs::is_regular_file(env)) throw Error(std::string("NVD_WEIGHTS: ") + env + " is not a file");
    return env;
  }
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path() / "weights" / kShippedWeightsFile);
    candidates.push_back(exe.parent_path() / ".." / "share" / "nvd" / "weights" / kShippedWeightsFile);
  }
  candidates.push_back(fs::path(NVD_INSTALL_WEIGHTS_DIR) / kShippedWeightsFile);
  candidates.push_back(fs::path(NVD_SOURCE_WEIGHTS_DIR) / kShippedWeightsFile);
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec).string();
  return "";
}

}  // namespace nvd::pipeline
