// The Winograd F(4x4x4, 3x3x3) conv (engine/ops/winograd_conv3d_op) against the CPU reference
// (net/cpu_ops.h conv3d) on odd shapes: channels 3, 5, 13, 256, edges 11x10x9 (partial tiles
// at every far edge) and 1, every fusion it takes, batches > 1 with tile blocks spanning
// samples, vec4 and 64-bit-pair stores. Bound: max relative error |gpu - cpu| / max(1, |cpu|)
// <= 1e-4. The whole network (Winograd on by default) is checked in network_test.cpp.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "engine/memory.h"
#include "engine/ops/winograd_conv3d_op.h"
#include "engine/recorder.h"
#include "tests/support/gpu_test.h"
#include "tests/vkunet/compare.h"
#include "tests/vkunet/conv_case.h"

using namespace nvd;
using namespace nvd::gpu;

namespace {

constexpr double kMaxRelativeError = 1e-4;
constexpr double kMaxNmse = 1e-7;

struct WinogradCase {
  int a_channels = 4, b_channels = 0, out_channels = 4;
  int depth = 11, height = 10, width = 9;
  bool upsampled = false, residual = false;
  ops::Epilogue activation = ops::Epilogue::ReLU;
  int packs_per_lane = 0;
  int tiles_per_lane = 0;
  bool wide_stores = true;
  int batch = 1;
};

class VkUNetWinograd : public nvd::testing::GpuTest {
 protected:
  double convError(const WinogradCase& c, uint32_t seed) {
    const net::ConvLayer layer = nvd::testing::randomConv(c.a_channels + c.b_channels, c.out_channels, 3, seed);
    const nvd::testing::ConvInputs in = nvd::testing::makeConvInputs(c, layer, seed);

    Arena weights(context(), MemoryClass::Weights);
    Arena activations(context(), MemoryClass::Activations);
    const ops::Conv3dSpec spec = nvd::testing::convSpec(c);
    ops::WinogradConv3dOp op(context(), weights, layer, spec, c.tiles_per_lane, c.wide_stores);
    EXPECT_EQ(op.wideStores(), c.wide_stores && context().info().shader_int64);
    ops::Conv3dIo io = nvd::testing::uploadConvInputs(context(), activations, in);
    const ops::PackedShape shape = op.outputShape();
    const Buffer& out = activations.allocate(shape.bytesPerSample() * c.batch);
    io.output = out;
    const ops::WinogradScratch scratch{activations.allocate(op.transformedBytes(uint32_t(c.batch))),
                                       activations.allocate(op.productBytes(uint32_t(c.batch)))};
    Recorder rec(context());
    op.record(rec, io, scratch, uint32_t(c.batch), "winograd");
    rec.submitAndWait();
    const double error = nvd::testing::maxRelativeError(
        nvd::testing::downloadUnpacked(context(), out, shape, c.batch, std::nanf("")), in.expected);
    std::printf("  %d+%d -> %d channels, %dx%dx%d x%d: max relative error %.3g\n", c.a_channels, c.b_channels,
                c.out_channels, c.depth, c.height, c.width, c.batch, error);
    return error;
  }
};

}  // namespace

// The transform of a kernel that is one tap: G picks column k of G per axis.
TEST(VkUNetWinogradKernel, TransformOfOneTap) {
  float g[27] = {}, u[216];
  g[(2 * 3 + 0) * 3 + 1] = 1.f;  // kd 2, kh 0, kw 1
  ops::winogradTransformKernel(g, u);
  const double G[6][3] = {{1.0 / 2, 0, 0},           {1.0 / 6, 1.0 / 6, 1.0 / 6},     {1.0 / 6, -1.0 / 6, 1.0 / 6},
                          {1.0 / 30, 1.0 / 15, 2.0 / 15}, {16.0 / 15, -8.0 / 15, 4.0 / 15}, {0, 0, 1.0 / 2}};
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c) EXPECT_FLOAT_EQ(u[(a * 6 + b) * 6 + c], float(G[a][2] * G[b][0] * G[c][1]));
}

TEST_F(VkUNetWinograd, OddChannelsAndEdges) {
  WinogradCase c;
  c.a_channels = 5;
  c.out_channels = 13;
  EXPECT_LE(convError(c, 1), kMaxRelativeError);
  c.a_channels = 3;
  c.out_channels = 5;
  c.activation = ops::Epilogue::None;
  EXPECT_LE(convError(c, 2), kMaxRelativeError);
}

TEST_F(VkUNetWinograd, EveryRegisterTile) {
  WinogradCase c;
  c.a_channels = 13;
  c.out_channels = 16;
  c.depth = 5;
  c.height = 4;
  c.width = 7;
  for (int p : {1, 2, 4})
    for (int t : {1, 3, 32}) {
      c.packs_per_lane = p;
      c.tiles_per_lane = t;
      EXPECT_LE(convError(c, 3), kMaxRelativeError) << "packs/lane " << p << " tiles/lane " << t;
    }
}

// 256 input channels (the deepest level's): the transforms' rounding summed over many
// channels, the case that rules out the points 0, +-1, +-2 in fp32.
TEST_F(VkUNetWinograd, ManyInputChannels) {
  WinogradCase c;
  c.a_channels = 256;
  c.out_channels = 8;
  c.depth = c.height = c.width = 8;
  EXPECT_LE(convError(c, 11), kMaxRelativeError);
}

TEST_F(VkUNetWinograd, OneVoxelEdges) {
  WinogradCase c;
  c.a_channels = 5;
  c.out_channels = 7;
  for (auto edges : {std::array<int, 3>{1, 1, 1}, {1, 5, 1}, {2, 1, 3}}) {
    c.depth = edges[0];
    c.height = edges[1];
    c.width = edges[2];
    EXPECT_LE(convError(c, 4), kMaxRelativeError) << edges[0] << "x" << edges[1] << "x" << edges[2];
  }
}

TEST_F(VkUNetWinograd, ResidualAfterReLUAndSigmoid) {
  WinogradCase c;
  c.a_channels = 13;
  c.out_channels = 13;
  c.residual = true;
  EXPECT_LE(convError(c, 5), kMaxRelativeError);
  c.residual = false;
  c.a_channels = 5;
  c.out_channels = 3;
  c.activation = ops::Epilogue::Sigmoid;
  EXPECT_LE(convError(c, 6), kMaxRelativeError);
}

TEST_F(VkUNetWinograd, ConcatenatedInputs) {
  WinogradCase c;
  c.a_channels = 5;
  c.b_channels = 3;
  c.out_channels = 5;
  EXPECT_LE(convError(c, 7), kMaxRelativeError);
  c.a_channels = 16;
  c.b_channels = 13;
  c.residual = true;
  EXPECT_LE(convError(c, 8), kMaxRelativeError);
}

// The vec4-store shaders (devices without shaderInt64; lavapipe has it, so the other cases
// run the 64-bit-pair variants).
TEST_F(VkUNetWinograd, Vec4Stores) {
  WinogradCase c;
  c.wide_stores = false;
  c.a_channels = 5;
  c.b_channels = 3;
  c.out_channels = 13;
  c.residual = true;
  c.batch = 2;
  EXPECT_LE(convError(c, 12), kMaxRelativeError);
}

TEST_F(VkUNetWinograd, BatchOfSamples) {
  WinogradCase c;
  c.a_channels = 5;
  c.out_channels = 6;
  c.batch = 3;
  c.residual = true;
  c.tiles_per_lane = 5;  // 27 tiles per sample: blocks straddle samples, the last one padded
  EXPECT_LE(convError(c, 10), kMaxRelativeError);
}

TEST_F(VkUNetWinograd, RejectsBadLayers) {
  Arena weights(context(), MemoryClass::Weights);
  ops::Conv3dSpec spec;
  spec.depth = spec.height = spec.width = 4;
  spec.a_channels = 4;
  EXPECT_THROW(ops::WinogradConv3dOp(context(), weights, nvd::testing::randomConv(4, 4, 1, 1), spec), nvd::Error);
  EXPECT_THROW(ops::WinogradConv3dOp(context(), weights, nvd::testing::randomConv(5, 4, 3, 1), spec), nvd::Error);
  spec.a_upsampled = true;  // stays on the direct conv's folded upsample
  spec.depth = spec.height = spec.width = 8;
  EXPECT_THROW(ops::WinogradConv3dOp(context(), weights, nvd::testing::randomConv(4, 4, 3, 1), spec), nvd::Error);
}

// Layers that differ only in shape and channel counts share their three pipelines: llvmpipe
// JIT-compiles a pipeline at its first dispatch, so per-layer variants cost every machine's
// first network run (shaders/unet_winograd_input.glsl). The other cases here run one
// pipeline over many shapes, so they check the shapes that come in push constants.
TEST_F(VkUNetWinograd, LayersWithOneRegisterTileShareThePipelines) {
  Arena weights(context(), MemoryClass::Weights);
  ops::Conv3dSpec first;
  first.depth = first.height = first.width = 16;  // 64 tiles: workgroups of 64
  first.a_channels = 8;
  first.packs_per_lane = 2;
  const ops::WinogradConv3dOp a(context(), weights, nvd::testing::randomConv(8, 8, 3, 1), first, 8);
  const size_t pipelines = context().pipelineCount();
  ops::Conv3dSpec second = first;
  second.depth = 12, second.height = 20, second.width = 16;  // 60 tiles: workgroups of 64 too
  second.a_channels = 4;
  second.b_channels = 12;
  const ops::WinogradConv3dOp b(context(), weights, nvd::testing::randomConv(16, 16, 3, 2), second, 8);
  EXPECT_EQ(context().pipelineCount(), pipelines);
}

// record() refuses buffers smaller than the batch needs, scratch included, with an error.
TEST_F(VkUNetWinograd, RejectsShortBuffers) {
  Arena weights(context(), MemoryClass::Weights);
  Arena activations(context(), MemoryClass::Activations);
  ops::Conv3dSpec spec;
  spec.depth = spec.height = spec.width = 8;  // 8 tiles per sample, blocks of 32
  spec.a_channels = 4;
  ops::WinogradConv3dOp op(context(), weights, nvd::testing::randomConv(4, 4, 3, 1), spec);
  ASSERT_LT(op.productBytes(1), op.productBytes(5));
  ops::Conv3dIo io;
  io.a = activations.allocate(op.aShape().bytesPerSample() * 5);
  io.output = activations.allocate(op.outputShape().bytesPerSample() * 5);
  const Buffer& transformed = activations.allocate(op.transformedBytes(5));
  const Buffer& products = activations.allocate(op.productBytes(5));
  const Buffer& short_products = activations.allocate(op.productBytes(1));
  Recorder rec(context());
  EXPECT_THROW(op.record(rec, io, {transformed, short_products}, 5, "short"), nvd::Error);
  EXPECT_THROW(op.record(rec, io, {transformed, products}, 6, "short"), nvd::Error);  // input for 5 samples
  EXPECT_NO_THROW(op.record(rec, io, {transformed, products}, 5, "fits"));
  rec.submitAndWait();
}
