// The whole U-Net on the Vulkan backend against the CPU reference (net::unetForward) with
// random folded weights from net's initialiser: NMSE <= 1e-7 over the logits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "engine/unet_vulkan.h"
#include "net/cpu_ops.h"
#include "tests/support/gpu_test.h"
#include "tests/vkunet/compare.h"

using namespace nvd;

namespace {

constexpr double kMaxNmse = 1e-7;

class VkUNetNetwork : public nvd::testing::GpuTest {
 protected:
  // Runs `count` random patches through both backends; returns the NMSE.
  double networkNmse(const net::UNetArchitecture& arch, int count, const gpu::VulkanUNetOptions& options,
                     int* max_batch = nullptr, int* winograd_layers = nullptr) {
    const net::FoldedUNet folded = net::foldBatchNorm(net::randomUNetWeights(arch, 11));
    const size_t in_floats = size_t(arch.input_channels) * net::kPatchVoxels;
    const size_t out_floats = size_t(arch.output_channels) * net::kPatchVoxels;
    std::vector<float> patches(in_floats * count), expected;
    nvd::testing::fillRandom(patches, 12);
    for (int n = 0; n < count; ++n) {
      net::Volume input(arch.input_channels, net::kPatchSize, net::kPatchSize, net::kPatchSize);
      std::copy_n(patches.begin() + std::ptrdiff_t(n * in_floats), in_floats, input.data.begin());
      const net::Volume out = net::unetForward(folded, input);
      expected.insert(expected.end(), out.data.begin(), out.data.end());
    }
    gpu::VulkanUNetBackend backend(folded, context(), options);
    if (max_batch) *max_batch = backend.maxBatch();
    if (winograd_layers) *winograd_layers = backend.winogradLayerCount();
    EXPECT_EQ(backend.architecture(), arch);
    std::vector<float> logits(out_floats * count, std::nanf(""));
    backend.forward(patches.data(), count, logits.data());
    const double error = nvd::testing::nmse(logits, expected);
    std::printf("  %s, %d patches, %d Winograd layers: NMSE %.3g\n", arch.describe().c_str(), count,
                backend.winogradLayerCount(), error);
    return error;
  }
};

}  // namespace

// The production tiles compile slowly on lavapipe (ops_test covers them per op), so the
// network runs a small tile; layer selection, fusions and wiring are the same.
static gpu::VulkanUNetOptions smallTiles() {
  gpu::VulkanUNetOptions options;
  options.voxels_per_lane = 4;
  options.packs_per_lane = 1;
  return options;
}

// The default layer choice: every 3x3x3 conv not reading an upsampled input on the Winograd
// path (edges >= 4: 16 of them), the rest direct.
// Base 2, depth 3, 3 inputs, 2 outputs: every kind of layer, quick to compile.
static net::UNetArchitecture narrowArchitecture() {
  net::UNetArchitecture arch;
  arch.base_width = 2;
  arch.depth = 3;
  arch.input_channels = 3;
  arch.output_channels = 2;
  return arch;
}

TEST_F(VkUNetNetwork, MatchesCpuReferenceDepth4) {
  net::UNetArchitecture arch;
  arch.base_width = 4;
  arch.depth = 4;
  int winograd_layers = 0;
  EXPECT_LE(networkNmse(arch, 2, smallTiles(), nullptr, &winograd_layers), kMaxNmse);
  EXPECT_EQ(winograd_layers, 16);
}

// Every conv on the direct path (winograd_min_edge 0).
TEST_F(VkUNetNetwork, MatchesCpuReferenceAllDirect) {
  gpu::VulkanUNetOptions options = smallTiles();
  options.winograd_min_edge = 0;
  int winograd_layers = -1;
  EXPECT_LE(networkNmse(narrowArchitecture(), 2, options, nullptr, &winograd_layers), kMaxNmse);
  EXPECT_EQ(winograd_layers, 0);
}

// max_batch 2 with 3 patches: two submissions, the second one a partial chunk.
TEST_F(VkUNetNetwork, SplitsBatchesIntoChunks) {
  gpu::VulkanUNetOptions options = smallTiles();
  options.max_batch = 2;
  int max_batch = 0;
  EXPECT_LE(networkNmse(narrowArchitecture(), 3, options, &max_batch), kMaxNmse);
  EXPECT_EQ(max_batch, 2);
}

TEST_F(VkUNetNetwork, RejectsBadOptions) {
  net::UNetArchitecture arch;
  arch.base_width = 2;
  arch.depth = 1;
  const net::FoldedUNet folded = net::foldBatchNorm(net::randomUNetWeights(arch, 1));
  gpu::VulkanUNetOptions options;
  options.max_batch = 0;
  EXPECT_THROW(gpu::VulkanUNetBackend backend(folded, context(), options), nvd::Error);
}
