// The weights that ship in weights/ (pipeline/shipped_weights.h) on the engine's Vulkan U-Net,
// with the production tiles `--boundary nvd` uses, and on the CPU reference, against the
// probabilities libtorch computed for the same patches at export (weights/nvdnet-parity/,
// weights/FORMAT.md "Parity files"): max abs error <= 5e-6 (measured on lavapipe: Vulkan
// 9.8e-7, CPU reference 1.2e-6, float rounding against libtorch's summation order).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/unet_vulkan.h"
#include "io/npy.h"
#include "net/backend.h"
#include "net/folded.h"
#include "net/weights.h"
#include "tests/support/gpu_test.h"

using namespace nvd;

namespace {

constexpr double kMaxAbsError = 5e-6;

class ShippedWeights : public nvd::testing::GpuTest {};

double worstProbabilityError(net::UNetBackend& backend, const std::vector<float>& inputs, int count,
                             const std::vector<float>& expected) {
  std::vector<float> logits(expected.size(), std::nanf(""));
  backend.forward(inputs.data(), count, logits.data());
  double worst = 0.0;
  for (size_t v = 0; v < logits.size(); ++v) {
    const double p = 1.0 / (1.0 + std::exp(-double(logits[v])));
    const double e = std::abs(p - double(expected[v]));
    if (!(e <= worst)) worst = e;  // NaN counts as the worst
  }
  return worst;
}

TEST_F(ShippedWeights, VulkanAndCpuMatchLibtorch) {
  // NVD_SOURCE_DIR in the environment: the GPU kit runs this binary in another checkout
  // (bench/gpu/run.sh), where the build's source folder does not exist.
  const char* source_dir = std::getenv("NVD_SOURCE_DIR");
  const std::string dir = std::string(source_dir && *source_dir ? source_dir : NVD_SOURCE_DIR) + "/weights/";
  const net::UNetWeights weights = net::readUNetWeights(dir + "nvdnet.nvdw");
  const io::NpyArray inputs = io::readNpy(dir + "nvdnet-parity/inputs.npy");
  const io::NpyArray probabilities = io::readNpy(dir + "nvdnet-parity/probabilities.npy");
  ASSERT_EQ(inputs.shape.size(), 5u);
  const int count = int(inputs.shape[0]);
  ASSERT_GE(count, 1);
  ASSERT_EQ(inputs.shape[1], size_t(weights.architecture.input_channels));
  ASSERT_EQ(probabilities.shape[0], size_t(count));
  ASSERT_EQ(probabilities.elementCount(), size_t(count) * weights.architecture.output_channels * net::kPatchVoxels);
  const std::vector<float> in = inputs.asFloat(), expected = probabilities.asFloat();
  const net::FoldedUNet folded = net::foldBatchNorm(weights);

  gpu::VulkanUNetBackend vulkan(folded, context(), gpu::VulkanUNetOptions{});
  const double vulkan_error = worstProbabilityError(vulkan, in, count, expected);
  net::CpuReferenceBackend cpu(folded);
  const double cpu_error = worstProbabilityError(cpu, in, count, expected);
  std::printf("  %s, %d parity patches: max |p - p_torch| Vulkan %.3g (%d Winograd layers), CPU reference %.3g\n",
              weights.architecture.describe().c_str(), count, vulkan_error, vulkan.winogradLayerCount(), cpu_error);
  EXPECT_LE(vulkan_error, kMaxAbsError);
  EXPECT_LE(cpu_error, kMaxAbsError);
}

}  // namespace
