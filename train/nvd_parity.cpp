// nvd-parity: checks a weight file against its parity folder (weights/FORMAT.md, "Parity
// files") on nvd's own CPU reference U-Net, the check test_vkunet_shipped_weights makes for the
// shipped file, without Vulkan. For a network trained elsewhere (train/gpu/): run here on what
// came back before it replaces weights/nvdnet.nvdw. Prints the max |p - p_torch| and fails
// above --max-error.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "train/tool_main.h"
#include "io/npy.h"
#include "net/backend.h"
#include "net/folded.h"
#include "net/weights.h"

namespace {

double worstParityError(const std::string& weights_path, const std::string& parity) {
  const nvd::net::UNetWeights weights = nvd::net::readUNetWeights(weights_path);
  const nvd::io::NpyArray inputs = nvd::io::readNpy(parity + "/inputs.npy");
  const nvd::io::NpyArray expected = nvd::io::readNpy(parity + "/probabilities.npy");
  const size_t voxels = size_t(nvd::net::kPatchVoxels);
  if (inputs.shape.size() != 5 || inputs.shape[0] < 1 || inputs.shape[1] != size_t(weights.architecture.input_channels))
    throw nvd::Error(parity + "/inputs.npy: expected (N, " + std::to_string(weights.architecture.input_channels) +
                     ", 32, 32, 32)");
  const int count = int(inputs.shape[0]);
  if (expected.elementCount() != size_t(count) * weights.architecture.output_channels * voxels)
    throw nvd::Error(parity + "/probabilities.npy: its size does not match inputs.npy and the network");
  const std::vector<float> in = inputs.asFloat(), want = expected.asFloat();
  nvd::net::CpuReferenceBackend backend(nvd::net::foldBatchNorm(weights));
  std::vector<float> logits(want.size());
  backend.forward(in.data(), count, logits.data());
  double worst = 0.0;
  for (size_t v = 0; v < logits.size(); ++v) {
    const double error = std::abs(1.0 / (1.0 + std::exp(-double(logits[v]))) - double(want[v]));
    if (!(error <= worst)) worst = error;  // NaN counts as the worst
  }
  std::printf("nvd-parity: %s (%s) on %d parity patches of %s: max |p - p_torch| %.3g on the CPU reference\n",
              weights_path.c_str(), weights.architecture.describe().c_str(), count, parity.c_str(), worst);
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvd-parity: a weight file on nvd's CPU reference U-Net against libtorch's parity probabilities"};
  std::string weights, parity;
  double max_error = 1e-4;
  app.add_option("--weights", weights, ".nvdw weight file")->required()->check(CLI::ExistingFile);
  app.add_option("--parity", parity, "parity folder (inputs.npy, probabilities.npy)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--max-error", max_error, "largest accepted |p - p_torch| (weights/FORMAT.md)")->capture_default_str();
  return nvd::train::runToolMain(app, "nvd-parity", argc, argv, [&] {
    const double worst = worstParityError(weights, parity);
    if (!(worst <= max_error)) {
      std::fprintf(stderr, "nvd-parity: error: max |p - p_torch| %.3g exceeds --max-error %.3g\n", worst, max_error);
      return 1;
    }
    return 0;
  });
}
