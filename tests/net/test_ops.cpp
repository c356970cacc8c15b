// Each CPU reference op against small hand-computed cases, BN folding against an unfolded
// conv followed by an explicit eval-mode batch norm, and the CPU backend against libtorch.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "io/npy.h"
#include "net/backend.h"
#include "net/cpu_ops.h"
#include "net/folded.h"
#include "net/weights.h"

using namespace nvd::net;

namespace {

ConvLayer makeConv(int in, int out, int kernel, std::vector<float> weight, std::vector<float> bias) {
  ConvLayer l;
  l.name = "test";
  l.in_channels = in;
  l.out_channels = out;
  l.kernel = kernel;
  l.weight = std::move(weight);
  l.bias = std::move(bias);
  return l;
}

Volume filled(int c, int d, int h, int w, float value) {
  Volume v(c, d, h, w);
  std::fill(v.data.begin(), v.data.end(), value);
  return v;
}

}  // namespace

TEST(NetOps, Conv3x3x3OnesCountsInBoundsNeighbours) {
  // All-ones input and kernel: each output is the number of in-bounds taps (zero padding)
  // plus the bias: 8 at a corner, 12 on an edge, 18 on a face centre, 27 in the middle.
  const Volume out = conv3d(filled(1, 3, 3, 3, 1.f), makeConv(1, 1, 3, std::vector<float>(27, 1.f), {0.5f}),
                            Activation::None);
  EXPECT_FLOAT_EQ(out.at(0, 0, 0, 0), 8.5f);
  EXPECT_FLOAT_EQ(out.at(0, 1, 0, 0), 12.5f);
  EXPECT_FLOAT_EQ(out.at(0, 1, 1, 0), 18.5f);
  EXPECT_FLOAT_EQ(out.at(0, 1, 1, 1), 27.5f);
  EXPECT_FLOAT_EQ(out.at(0, 2, 2, 2), 8.5f);
}

TEST(NetOps, Conv3x3x3IsCrossCorrelationLikePyTorch) {
  // A unit impulse at the centre: out[p] = W[2 - p] (cross-correlation, not convolution).
  Volume impulse(1, 3, 3, 3);
  impulse.at(0, 1, 1, 1) = 1.f;
  std::vector<float> w(27);
  for (int t = 0; t < 27; ++t) w[size_t(t)] = float(t + 1);  // W[kd][kh][kw] = 9kd + 3kh + kw + 1
  const Volume out = conv3d(impulse, makeConv(1, 1, 3, w, {0.f}), Activation::None);
  EXPECT_FLOAT_EQ(out.at(0, 0, 0, 0), 27.f);  // W[2][2][2]
  EXPECT_FLOAT_EQ(out.at(0, 2, 2, 2), 1.f);   // W[0][0][0]
  EXPECT_FLOAT_EQ(out.at(0, 0, 1, 2), 22.f);  // W[2][1][0] = 18 + 3 + 0 + 1
  EXPECT_FLOAT_EQ(out.at(0, 1, 1, 1), 14.f);  // W[1][1][1]
}

TEST(NetOps, Conv3x3x3SumsInputChannels) {
  // Two input channels with constant values 1 and 2; kernel of output 0 is 1 on channel 0's
  // centre tap and 10 on channel 1's centre tap; output 1 uses all-ones on channel 1 only.
  Volume in(2, 3, 3, 3);
  std::fill(in.data.begin(), in.data.begin() + 27, 1.f);
  std::fill(in.data.begin() + 27, in.data.end(), 2.f);
  std::vector<float> w(2 * 2 * 27, 0.f);
  w[13] = 1.f;                               // out 0, in 0, centre
  w[27 + 13] = 10.f;                         // out 0, in 1, centre
  for (int t = 0; t < 27; ++t) w[size_t(81 + t)] = 1.f;  // out 1, in 1
  const Volume out = conv3d(in, makeConv(2, 2, 3, w, {0.f, -1.f}), Activation::None);
  EXPECT_FLOAT_EQ(out.at(0, 0, 0, 0), 21.f);
  EXPECT_FLOAT_EQ(out.at(1, 1, 1, 1), 53.f);  // 27 * 2 - 1
  EXPECT_FLOAT_EQ(out.at(1, 0, 0, 0), 15.f);  // 8 * 2 - 1
}

TEST(NetOps, PointwiseConvWithReluAndResidualAfterRelu) {
  // 1x1x1, 2 -> 2: out0 = x0 - x1, out1 = 2 x0 + 3 x1 + 1; ReLU, then + residual.
  Volume in(2, 1, 1, 2);
  in.at(0, 0, 0, 0) = 1.f, in.at(1, 0, 0, 0) = 4.f;
  in.at(0, 0, 0, 1) = 5.f, in.at(1, 0, 0, 1) = -1.f;
  const ConvLayer l = makeConv(2, 2, 1, {1.f, -1.f, 2.f, 3.f}, {0.f, 1.f});
  const Volume plain = conv3d(in, l, Activation::None);
  EXPECT_FLOAT_EQ(plain.at(0, 0, 0, 0), -3.f);
  EXPECT_FLOAT_EQ(plain.at(0, 0, 0, 1), 6.f);
  EXPECT_FLOAT_EQ(plain.at(1, 0, 0, 0), 15.f);
  EXPECT_FLOAT_EQ(plain.at(1, 0, 0, 1), 8.f);
  Volume residual = filled(2, 1, 1, 2, 0.25f);
  const Volume fused = conv3d(in, l, Activation::ReLU, &residual);
  EXPECT_FLOAT_EQ(fused.at(0, 0, 0, 0), 0.25f);  // ReLU(-3) + 0.25: residual is added after the ReLU
  EXPECT_FLOAT_EQ(fused.at(0, 0, 0, 1), 6.25f);
  EXPECT_FLOAT_EQ(fused.at(1, 0, 0, 0), 15.25f);
}

TEST(NetOps, MaxPool2TakesEachBlockMaximum) {
  Volume in(1, 2, 2, 4);
  const float values[16] = {1, 9, -3, -2,   // d0 h0
                            4, 2, -8, -1,   // d0 h1
                            0, 3, -7, -5,   // d1 h0
                            7, 5, -6, -4};  // d1 h1
  std::copy(values, values + 16, in.data.begin());
  const Volume out = maxPool2(in);
  ASSERT_EQ(out.depth, 1);
  ASSERT_EQ(out.width, 2);
  EXPECT_FLOAT_EQ(out.at(0, 0, 0, 0), 9.f);
  EXPECT_FLOAT_EQ(out.at(0, 0, 0, 1), -1.f);
  EXPECT_THROW(maxPool2(Volume(1, 3, 2, 2)), nvd::Error);
}

TEST(NetOps, UpsampleNearest2RepeatsEachVoxel) {
  Volume in(2, 1, 1, 2);
  in.data = {1.f, 2.f, 3.f, 4.f};
  const Volume out = upsampleNearest2(in);
  ASSERT_EQ(out.channels, 2);
  ASSERT_EQ(out.depth, 2);
  ASSERT_EQ(out.width, 4);
  for (int d = 0; d < 2; ++d)
    for (int h = 0; h < 2; ++h) {
      EXPECT_FLOAT_EQ(out.at(0, d, h, 0), 1.f);
      EXPECT_FLOAT_EQ(out.at(0, d, h, 1), 1.f);
      EXPECT_FLOAT_EQ(out.at(0, d, h, 2), 2.f);
      EXPECT_FLOAT_EQ(out.at(1, d, h, 3), 4.f);
    }
}

TEST(NetOps, ConcatPutsFirstChannelsFirst) {
  const Volume out = concatChannels(filled(1, 2, 2, 2, 1.f), filled(2, 2, 2, 2, 2.f));
  ASSERT_EQ(out.channels, 3);
  EXPECT_FLOAT_EQ(out.at(0, 1, 1, 1), 1.f);
  EXPECT_FLOAT_EQ(out.at(1, 0, 0, 0), 2.f);
  EXPECT_FLOAT_EQ(out.at(2, 1, 0, 1), 2.f);
}

TEST(NetOps, Sigmoid) {
  EXPECT_FLOAT_EQ(sigmoid(0.f), 0.5f);
  EXPECT_NEAR(sigmoid(std::log(3.f)), 0.75f, 1e-7);
  EXPECT_NEAR(sigmoid(-std::log(3.f)), 0.25f, 1e-7);
}

TEST(NetOps, BatchNormFoldingEqualsConvThenBatchNorm) {
  UNetArchitecture arch;
  arch.base_width = 2;
  const UNetWeights weights = randomUNetWeights(arch, 7);
  const FoldedUNet folded = foldBatchNorm(weights);

  // Stem (1x1) and the first conv of encoder block 1 (3x3x3, 4 -> 8).
  struct Case {
    std::string conv, bn;
    const ConvLayer* folded;
  };
  const Case cases[] = {{"conv1.0", "conv1.1", &folded.stem}, {"conv.1.conv1.0", "conv.1.conv1.1", &folded.encoder[1].first}};
  for (const Case& c : cases) {
    ConvLayer raw;
    raw.name = c.conv;
    raw.weight = weights.get(c.conv + ".weight").values;
    raw.bias = weights.get(c.conv + ".bias").values;
    raw.out_channels = int(weights.get(c.conv + ".weight").shape[0]);
    raw.in_channels = int(weights.get(c.conv + ".weight").shape[1]);
    raw.kernel = int(weights.get(c.conv + ".weight").shape[2]);
    Volume in(raw.in_channels, 4, 4, 4);
    for (size_t i = 0; i < in.data.size(); ++i) in.data[i] = std::sin(0.7f * float(i)) * 2.f;
    const Volume unfolded = conv3d(in, raw, Activation::None);
    const Volume fused = conv3d(in, *c.folded, Activation::None);
    const auto& gamma = weights.get(c.bn + ".weight").values;
    const auto& beta = weights.get(c.bn + ".bias").values;
    const auto& mean = weights.get(c.bn + ".running_mean").values;
    const auto& var = weights.get(c.bn + ".running_var").values;
    for (int o = 0; o < raw.out_channels; ++o)
      for (size_t v = 0; v < unfolded.voxels(); ++v) {
        const float bn = gamma[size_t(o)] * (unfolded.channel(o)[v] - mean[size_t(o)]) /
                             std::sqrt(var[size_t(o)] + 1e-5f) + beta[size_t(o)];
        EXPECT_NEAR(fused.channel(o)[v], bn, 1e-5f) << c.conv << " channel " << o;
      }
  }
  // The up-convs have no BN: folding leaves them untouched.
  EXPECT_EQ(folded.up[0].weight, weights.get("up.0.up.1.weight").values);
  EXPECT_EQ(folded.head.bias, weights.get("Conv_1x1.bias").values);
}

TEST(NetOps, TinyNetworkForwardShapes) {
  UNetArchitecture arch;
  arch.base_width = 2;
  const FoldedUNet net = foldBatchNorm(randomUNetWeights(arch, 3));
  Volume in(4, kPatchSize, kPatchSize, kPatchSize);
  for (size_t i = 0; i < in.data.size(); ++i) in.data[i] = std::cos(0.01f * float(i));
  const Volume logits = unetForward(net, in);
  ASSERT_EQ(logits.channels, 1);
  ASSERT_EQ(logits.depth, kPatchSize);
  for (float v : logits.data) ASSERT_TRUE(std::isfinite(v));

  EXPECT_THROW(unetForward(net, Volume(4, 24, 24, 24)), nvd::Error);  // not a multiple of 16
}

// The CPU backend, a batch at once, against an implementation it shares nothing with: the
// probabilities libtorch computed at export for the shipped weights' parity patches
// (weights/FORMAT.md "Parity files"). Measured: max |p - p_torch| 1.2e-6, float rounding in
// another summation order; an off-by-one tap, a lost bias or a patch mixed up in the batch
// reads far above 5e-6.
TEST(NetOps, CpuBackendMatchesLibtorchOnTheParityPatches) {
  const std::string dir = std::string(NVD_SOURCE_DIR) + "/weights/";
  const UNetWeights weights = readUNetWeights(dir + "nvdnet.nvdw");
  const nvd::io::NpyArray inputs = nvd::io::readNpy(dir + "nvdnet-parity/inputs.npy");
  const nvd::io::NpyArray probabilities = nvd::io::readNpy(dir + "nvdnet-parity/probabilities.npy");
  const int count = int(inputs.shape.at(0));
  ASSERT_GE(count, 2);  // a batch, so that mixing patches up shows
  ASSERT_EQ(probabilities.elementCount(), size_t(count) * weights.architecture.output_channels * kPatchVoxels);
  const std::vector<float> in = inputs.asFloat(), expected = probabilities.asFloat();
  CpuReferenceBackend backend(foldBatchNorm(weights));
  std::vector<float> logits(expected.size(), std::nanf(""));
  backend.forward(in.data(), count, logits.data());
  double worst = 0.0;
  for (size_t v = 0; v < logits.size(); ++v) {
    const double p = 1.0 / (1.0 + std::exp(-double(logits[v])));
    const double e = std::abs(p - double(expected[v]));
    if (!(e <= worst)) worst = e;  // NaN counts as the worst
  }
  std::printf("  %d parity patches: max |p - p_torch| %.3g\n", count, worst);
  EXPECT_LE(worst, 5e-6);
}
