#pragma once
// Where the trained NVD-Net weights that ship with nvd are found, so `--boundary nvd` needs no
// --weights and the network can be the default boundary. Looked for, first hit wins:
//   1. $NVD_WEIGHTS (a weight file; set but missing is an error, not a silent fallback);
//   2. next to the executable: <dir of /proc/self/exe>/weights/nvdnet.nvdw (the build tree);
//   3. the installed data folder beside it: <exe dir>/../share/nvd/weights/nvdnet.nvdw;
//   4. the data folder this build installs to (CMAKE_INSTALL_FULL_DATADIR/nvd/weights), for
//      callers that are not the nvd executable (the Python module, embedding programs);
//   5. the source tree's weights/ folder this build was configured from.
#include <string>

namespace nvd::pipeline {

constexpr const char* kShippedWeightsFile = "nvdnet.nvdw";

// The path of the shipped weights, or "" when this installation has none. Throws nvd::Error
// when $NVD_WEIGHTS names a file that does not exist.
std::string findShippedWeights();

}  // namespace nvd::pipeline
