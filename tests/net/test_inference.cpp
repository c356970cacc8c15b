// Whole-grid driver: exact scatter of the patch centres, TTA with a flip-equivariant
// backend, band skipping and batching, with fake backends whose output is known.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"
#include "net/cpu_ops.h"
#include "net/folded.h"
#include "net/weights.h"
#include "net/inference.h"

using namespace nvd;
using namespace nvd::net;

namespace {

size_t local(int d, int h, int w) { return (size_t(d) * kPatchSize + h) * kPatchSize + w; }

// A backend computing logits voxel by voxel from the patch through `rule(patch, d, h, w)`,
// where patch(c, d, h, w) reads the input with zero outside the patch (like zero padding).
class FunctionBackend : public UNetBackend {
 public:
  using Reader = std::function<float(int, int, int, int)>;
  using Rule = std::function<float(const Reader&, int, int, int)>;
  explicit FunctionBackend(Rule rule, int max_batch = 0) : rule_(std::move(rule)), max_batch_(max_batch) {}
  std::string name() const override { return "test-function"; }
  std::string device() const override { return "test"; }
  const UNetArchitecture& architecture() const override { return arch_; }
  int maxBatch() const override { return max_batch_; }
  void forward(const float* patches, int count, float* logits) override {
    ++calls;
    patches_seen += count;
    largest_batch = std::max(largest_batch, count);
    for (int n = 0; n < count; ++n) {
      const float* p = patches + size_t(n) * 4 * kPatchVoxels;
      const Reader read = [p](int c, int d, int h, int w) {
        if (d < 0 || h < 0 || w < 0 || d >= kPatchSize || h >= kPatchSize || w >= kPatchSize) return 0.f;
        return p[size_t(c) * kPatchVoxels + local(d, h, w)];
      };
      for (int d = 0; d < kPatchSize; ++d)
        for (int h = 0; h < kPatchSize; ++h)
          for (int w = 0; w < kPatchSize; ++w) logits[size_t(n) * kPatchVoxels + local(d, h, w)] = rule_(read, d, h, w);
    }
  }
  int calls = 0, patches_seen = 0, largest_batch = 0;

 private:
  UNetArchitecture arch_;
  Rule rule_;
  int max_batch_;
};

// A known logit for every global voxel, sensitive to each coordinate.
float indexLogit(int i, int j, int k) { return float((i * 31 + j * 17 + k * 7) % 23 - 11) * 0.37f; }

// d = 0 (inside the band) and g = the global node index, so a backend can recover where a
// patch voxel came from.
UdfGrid indexGrid(int r) {
  UdfGrid g(r, 4);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j)
      for (int k = 0; k < r; ++k) {
        g.at(i, j, k, 1) = float(i), g.at(i, j, k, 2) = float(j), g.at(i, j, k, 3) = float(k);
      }
  return g;
}

// Deterministic, asymmetric values: d in [0, 0.1], g components in [-1, 1].
UdfGrid wobblyGrid(int r) {
  UdfGrid g(r, 4);
  for (size_t n = 0; n < g.nodeCount(); ++n) {
    g.data[n * 4 + 0] = 0.05f + 0.05f * std::sin(0.37f * float(n));
    g.data[n * 4 + 1] = std::sin(1.3f * float(n) + 0.2f);
    g.data[n * 4 + 2] = std::cos(0.7f * float(n));
    g.data[n * 4 + 3] = std::sin(2.9f * float(n) + 1.f);
  }
  return g;
}

bool inCentres(int i, int r) { return i >= 8 && i <= r - 9; }

}  // namespace

TEST(NetInference, PatchCentresTileVoxels8ToRMinus9Exactly) {
  const int r = 64;
  FunctionBackend backend([](const FunctionBackend::Reader& p, int d, int h, int w) {
    return indexLogit(int(p(1, d, h, w)), int(p(2, d, h, w)), int(p(3, d, h, w)));
  });
  InferenceOptions options;
  options.flip_tta = false;
  options.keep_probabilities = true;
  options.batch_size = 5;
  const InferenceResult result = predictBoundary(indexGrid(r), backend, options);

  EXPECT_EQ(patchesPerAxis(r), 3);
  EXPECT_EQ(result.stats.patches_total, 27);
  EXPECT_EQ(result.stats.patches_run, 27);
  EXPECT_EQ(result.stats.patches_skipped, 0);
  EXPECT_EQ(backend.patches_seen, 27);
  EXPECT_EQ(backend.largest_batch, 5);
  ASSERT_EQ(result.probability.resolution, r);
  int64_t ones = 0;
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j)
      for (int k = 0; k < r; ++k) {
        const float prob = result.probability.at(i, j, k);
        const uint8_t mask = result.mask.at(i, j, k);
        ones += mask;
        if (inCentres(i, r) && inCentres(j, r) && inCentres(k, r)) {
          ASSERT_EQ(prob, sigmoid(indexLogit(i, j, k))) << i << "," << j << "," << k;
          ASSERT_EQ(mask, prob > 0.5f ? 1 : 0);
        } else {
          ASSERT_EQ(mask, 1) << "shell voxel " << i << "," << j << "," << k;
          ASSERT_EQ(prob, 1.f);
        }
      }
  EXPECT_EQ(result.stats.boundary_voxels, ones);
}

TEST(NetInference, FlipTtaOfAnEquivariantBackendChangesNothing) {
  // logit = div g (central differences) + a symmetric stencil of d. Mirroring axis a and
  // negating g_a maps this function onto itself, so the 4 TTA passes agree with the identity.
  FunctionBackend equivariant([](const FunctionBackend::Reader& p, int d, int h, int w) {
    const float divergence = p(1, d + 1, h, w) - p(1, d - 1, h, w) + p(2, d, h + 1, w) - p(2, d, h - 1, w) +
                             p(3, d, h, w + 1) - p(3, d, h, w - 1);
    const float neighbours = p(0, d + 1, h, w) + p(0, d - 1, h, w) + p(0, d, h + 1, w) + p(0, d, h - 1, w) +
                             p(0, d, h, w + 1) + p(0, d, h, w - 1);
    return 2.f * divergence + 10.f * (neighbours - 6.f * p(0, d, h, w)) - 0.1f;
  });
  const UdfGrid udf = wobblyGrid(48);
  InferenceOptions options;
  options.keep_probabilities = true;
  options.flip_tta = false;
  const InferenceResult plain = predictBoundary(udf, equivariant, options);
  options.flip_tta = true;
  const InferenceResult tta = predictBoundary(udf, equivariant, options);
  EXPECT_EQ(tta.stats.network_patch_evaluations, 4 * tta.stats.patches_run);
  EXPECT_EQ(plain.stats.patches_run, 8);
  double max_diff = 0.0;
  for (size_t n = 0; n < plain.probability.data.size(); ++n)
    max_diff = std::max(max_diff, double(std::abs(plain.probability.data[n] - tta.probability.data[n])));
  EXPECT_LT(max_diff, 1e-6);
  EXPECT_EQ(plain.mask.data, tta.mask.data);

  // Control: differentiating g_y along x is not equivariant under the x flip, so TTA must
  // change the result (it really mirrors the patches).
  FunctionBackend skewed([](const FunctionBackend::Reader& p, int d, int h, int w) {
    return 3.f * (p(2, d + 1, h, w) - p(2, d - 1, h, w));
  });
  options.flip_tta = false;
  const InferenceResult skew_plain = predictBoundary(udf, skewed, options);
  options.flip_tta = true;
  const InferenceResult skew_tta = predictBoundary(udf, skewed, options);
  double skew_diff = 0.0;
  for (size_t n = 0; n < skew_plain.probability.data.size(); ++n)
    skew_diff = std::max(skew_diff, double(std::abs(skew_plain.probability.data[n] - skew_tta.probability.data[n])));
  EXPECT_GT(skew_diff, 0.1);
}

TEST(NetInference, FlipTtaAveragesProbabilitiesOfTheFourPasses) {
  // logit = 4 g_x: only the x pass negates g_x (its mirror is undone on the output), the
  // identity, y and z passes see +4 g_x, so the probability is (3 s(4 g_x) + s(-4 g_x)) / 4.
  FunctionBackend linear([](const FunctionBackend::Reader& p, int d, int h, int w) { return 4.f * p(1, d, h, w); });
  const UdfGrid udf = wobblyGrid(32);
  InferenceOptions options;
  options.keep_probabilities = true;
  const InferenceResult tta = predictBoundary(udf, linear, options);
  for (int i = 8; i < 24; ++i)
    for (int j = 8; j < 24; ++j)
      for (int k = 8; k < 24; ++k) {
        const float g = udf.at(i, j, k, 1);
        const float expected = (3.f * sigmoid(4.f * g) + sigmoid(-4.f * g)) / 4.f;
        ASSERT_NEAR(tta.probability.at(i, j, k), expected, 1e-6);
      }
}

TEST(NetInference, PatchesWithoutBandVoxelsInTheirCentreAreSkipped) {
  const int r = 64;
  UdfGrid udf(r, 4, 1.f);  // d = 1 everywhere: far from any surface
  udf.at(10, 10, 10, 0) = 0.01f;  // centre of patch (0,0,0)
  udf.at(23, 23, 23, 0) = 0.07f;  // also patch (0,0,0); d <= band counts
  udf.at(24, 8, 8, 0) = 0.05f;    // patch (1,0,0)
  udf.at(40, 30, 50, 0) = 0.f;    // patch (2,1,2)
  udf.at(3, 3, 3, 0) = 0.f;       // in the shell: no patch claims it
  udf.at(30, 30, 30, 0) = 0.0701f;  // just outside the band
  FunctionBackend always_boundary([](const FunctionBackend::Reader&, int, int, int) { return 5.f; }, 2);
  InferenceOptions options;
  options.batch_size = 16;  // capped to the backend's maxBatch of 2
  const InferenceResult result = predictBoundary(udf, always_boundary, options);
  EXPECT_EQ(result.stats.patches_total, 27);
  EXPECT_EQ(result.stats.patches_run, 3);
  EXPECT_EQ(result.stats.patches_skipped, 24);
  EXPECT_EQ(always_boundary.patches_seen, 3 * 4);  // 3 patches x 4 TTA passes
  EXPECT_EQ(always_boundary.largest_batch, 2);
  const int64_t shell = int64_t(r) * r * r - int64_t(r - 16) * (r - 16) * (r - 16);
  EXPECT_EQ(result.stats.boundary_voxels, shell + 3 * 16 * 16 * 16);
  EXPECT_EQ(result.mask.at(8, 8, 8), 1);     // run patch (0,0,0)
  EXPECT_EQ(result.mask.at(55, 39, 55), 1);  // run patch (2,1,2)
  EXPECT_EQ(result.mask.at(30, 30, 30), 0);  // skipped patch (1,1,1): not boundary
  EXPECT_EQ(result.mask.at(2, 30, 30), 1);   // shell

  options.band = -1.f;  // run everything
  FunctionBackend counter([](const FunctionBackend::Reader&, int, int, int) { return -5.f; });
  options.flip_tta = false;
  EXPECT_EQ(predictBoundary(udf, counter, options).stats.patches_skipped, 0);
  EXPECT_EQ(counter.patches_seen, 27);
}

TEST(NetInference, RejectsGridsThatDoNotFit) {
  FunctionBackend backend([](const FunctionBackend::Reader&, int, int, int) { return 0.f; });
  EXPECT_THROW(predictBoundary(UdfGrid(40, 4), backend), Error);  // not a multiple of 16
  EXPECT_THROW(predictBoundary(UdfGrid(16, 4), backend), Error);  // smaller than a patch
  EXPECT_THROW(predictBoundary(UdfGrid(32, 3), backend), Error);  // wrong channel count
  InferenceOptions bad;
  bad.batch_size = 0;
  EXPECT_THROW(predictBoundary(UdfGrid(32, 4), backend, bad), Error);
}

TEST(NetInference, CpuReferenceBackendThroughTheDriverMatchesTheForward) {
  // R = 32 is a single patch: without TTA the driver's probability at a centre voxel is the
  // sigmoid of the network's logit there; with TTA it is the mean over the identity and the
  // three mirrored evaluations (mirror axis a, negate g_a, run, read the mirrored voxel),
  // computed here by hand with unetForward.
  UNetArchitecture arch;
  arch.base_width = 2;
  const FoldedUNet net = foldBatchNorm(randomUNetWeights(arch, 21));
  CpuReferenceBackend backend(net);
  const UdfGrid udf = wobblyGrid(32);

  std::vector<Volume> pass_logits;  // [0] identity, [1 + a] mirrored along axis a
  for (int pass = 0; pass < 4; ++pass) {
    const int axis = pass - 1;
    Volume input(4, kPatchSize, kPatchSize, kPatchSize);
    for (int c = 0; c < 4; ++c)
      for (int i = 0; i < 32; ++i)
        for (int j = 0; j < 32; ++j)
          for (int k = 0; k < 32; ++k) {
            const int src[3] = {axis == 0 ? 31 - i : i, axis == 1 ? 31 - j : j, axis == 2 ? 31 - k : k};
            const float sign = (axis >= 0 && c == axis + 1) ? -1.f : 1.f;
            input.at(c, i, j, k) = sign * udf.at(src[0], src[1], src[2], c);
          }
    pass_logits.push_back(unetForward(net, input));
  }

  InferenceOptions options;
  options.keep_probabilities = true;
  options.flip_tta = false;
  const InferenceResult plain = predictBoundary(udf, backend, options);
  options.flip_tta = true;
  const InferenceResult tta = predictBoundary(udf, backend, options);
  double max_tta_change = 0.0;
  for (int i = 8; i < 24; ++i)
    for (int j = 8; j < 24; ++j)
      for (int k = 8; k < 24; ++k) {
        const float p = sigmoid(pass_logits[0].at(0, i, j, k));
        ASSERT_EQ(plain.probability.at(i, j, k), p);
        ASSERT_EQ(plain.mask.at(i, j, k), p > 0.5f ? 1 : 0);
        const float mean = (p + sigmoid(pass_logits[1].at(0, 31 - i, j, k)) + sigmoid(pass_logits[2].at(0, i, 31 - j, k)) +
                            sigmoid(pass_logits[3].at(0, i, j, 31 - k))) / 4.f;
        ASSERT_NEAR(tta.probability.at(i, j, k), mean, 1e-6);
        max_tta_change = std::max(max_tta_change, double(std::abs(mean - p)));
      }
  EXPECT_GT(max_tta_change, 1e-4);  // a random network is not flip-equivariant
}
