// The whole U-Net on the Vulkan backend against the CPU reference (net::unetForward) with
// random folded weights from net's initialiser: NMSE <= 3e-11 over the logits (measured on
// lavapipe: 6.9e-12 at most, float rounding in a different summation order; an off-by-one tap
// or a wrong bias reads orders of magnitude above).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "engine/unet_vulkan.h"
#include "net/cpu_ops.h"
#include "net/inference.h"
#include "tests/support/gpu_test.h"
#include "tests/vkunet/compare.h"

using namespace nvd;

namespace {

constexpr double kMaxNmse = 3e-11;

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

// Whole-grid inference (net::predictBoundary: 8 patches at R = 48, flip TTA, batches larger
// than a chunk) with the Vulkan backend against the CPU reference backend: the same
// probabilities (within 4e-6; measured 1.1e-6 on lavapipe), and the same mask wherever a
// probability is not within 1e-4 of the threshold.
TEST_F(VkUNetNetwork, WholeGridMatchesCpuBackend) {
  net::UNetArchitecture arch;  // the paper's inputs (d, g) and output, narrow
  arch.base_width = 2;
  arch.depth = 3;
  const net::FoldedUNet folded = net::foldBatchNorm(net::randomUNetWeights(arch, 21));
  UdfGrid udf(48, 4);
  for (size_t n = 0; n < udf.nodeCount(); ++n) {
    udf.data[n * 4 + 0] = 0.05f + 0.05f * std::sin(0.37f * float(n));
    udf.data[n * 4 + 1] = std::sin(1.3f * float(n) + 0.2f);
    udf.data[n * 4 + 2] = std::cos(0.7f * float(n));
    udf.data[n * 4 + 3] = std::sin(2.9f * float(n) + 1.f);
  }
  net::InferenceOptions options;
  options.keep_probabilities = true;
  options.batch_size = 12;
  gpu::VulkanUNetOptions vulkan_options = smallTiles();
  vulkan_options.max_batch = 5;
  gpu::VulkanUNetBackend vulkan(folded, context(), vulkan_options);
  net::CpuReferenceBackend cpu(folded);
  const net::InferenceResult a = net::predictBoundary(udf, vulkan, options);
  const net::InferenceResult b = net::predictBoundary(udf, cpu, options);
  ASSERT_EQ(a.probability.data.size(), b.probability.data.size());
  double worst = 0.0;
  size_t mask_differs = 0;
  for (size_t n = 0; n < b.probability.data.size(); ++n) {
    const double diff = std::abs(double(a.probability.data[n]) - double(b.probability.data[n]));
    if (!(diff <= worst)) worst = diff;
    if (a.mask.data[n] != b.mask.data[n] && std::abs(b.probability.data[n] - options.threshold) > 1e-4f) ++mask_differs;
  }
  std::printf("  R=48, %lld patch evaluations: max probability difference %.3g\n",
              (long long)a.stats.network_patch_evaluations, worst);
  EXPECT_EQ(a.stats.network_patch_evaluations, 8 * 4);
  EXPECT_LE(worst, 4e-6);
  EXPECT_EQ(mask_differs, 0u);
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
