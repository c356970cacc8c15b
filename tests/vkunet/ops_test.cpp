// Every U-Net op of engine/ops/ against the CPU reference (net/cpu_ops.h) on odd shapes:
// channel counts that are not multiples of 4, edges like 11x10x9 and 1, several register
// tiles, both weight paths (uniform and storage buffer), batches > 1. Bound: max relative
// error |gpu - cpu| / max(1, |cpu|) <= 1e-4.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/error.h"
#include "engine/memory.h"
#include "engine/ops/conv3d_op.h"
#include "engine/ops/maxpool_op.h"
#include "engine/recorder.h"
#include "tests/support/gpu_test.h"
#include "tests/vkunet/compare.h"
#include "tests/vkunet/conv_case.h"

using namespace nvd;
using namespace nvd::gpu;

namespace {

constexpr double kMaxRelativeError = 1e-4;

struct ConvCase {
  int a_channels = 4, b_channels = 0, out_channels = 4, kernel = 3;
  int depth = 11, height = 10, width = 9;  // output edges
  bool upsampled = false, residual = false;
  ops::Epilogue activation = ops::Epilogue::ReLU;
  // A small tile by default: lavapipe's JIT time grows with the unrolled tile and every
  // shape is a new pipeline; ProductionTiles runs the backend's tiles (0 = op default).
  int voxels_per_lane = 2, packs_per_lane = 2;
  int batch = 1;
};

using nvd::testing::downloadUnpacked;
using nvd::testing::uploadPacked;

class VkUNetOps : public nvd::testing::GpuTest {
 protected:
  // Max relative error of the conv op against the CPU reference on random data.
  double convError(const ConvCase& c, uint32_t seed) {
    const int in_channels = c.a_channels + c.b_channels;
    const net::ConvLayer layer = nvd::testing::randomConv(in_channels, c.out_channels, c.kernel, seed);
    const nvd::testing::ConvInputs in = nvd::testing::makeConvInputs(c, layer, seed);

    Arena weights(context(), MemoryClass::Weights);
    Arena activations(context(), MemoryClass::Activations);
    ops::Conv3dSpec spec = nvd::testing::convSpec(c);
    spec.voxels_per_lane = c.voxels_per_lane;
    ops::Conv3dOp op(context(), weights, layer, spec);
    ops::Conv3dIo io = nvd::testing::uploadConvInputs(context(), activations, in);
    const Buffer& out = activations.allocate(op.outputShape().bytesPerSample() * c.batch);
    io.output = out;
    Recorder rec(context());
    op.record(rec, io, uint32_t(c.batch), "conv");
    rec.submitAndWait();
    return nvd::testing::maxRelativeError(downloadUnpacked(context(), out, op.outputShape(), c.batch), in.expected);
  }
};

}  // namespace

TEST_F(VkUNetOps, Conv3x3OddChannelsAndEdges) {
  ConvCase c;
  c.a_channels = 5;
  c.out_channels = 13;
  EXPECT_LE(convError(c, 1), kMaxRelativeError);
  c.a_channels = 3;
  c.out_channels = 5;
  c.activation = ops::Epilogue::None;
  EXPECT_LE(convError(c, 2), kMaxRelativeError);
}

TEST_F(VkUNetOps, Conv3x3EveryRegisterTile) {
  ConvCase c;
  c.a_channels = 6;
  c.out_channels = 16;
  c.depth = 5;
  c.height = 4;
  c.width = 7;
  for (auto tile : {std::array<int, 2>{1, 1}, {2, 4}, {3, 2}, {4, 2}, {5, 1}}) {
      const int v = tile[0], p = tile[1];
      c.voxels_per_lane = v;
      c.packs_per_lane = p;
      EXPECT_LE(convError(c, 3), kMaxRelativeError) << "voxels/lane " << v << " packs/lane " << p;
    }
  // A large tile (16 voxels x 2 packs) on one and on several input packs of A and B.
  c.voxels_per_lane = 16;
  c.packs_per_lane = 2;
  c.width = 19;
  for (int in : {3, 12}) {
    c.a_channels = in;
    EXPECT_LE(convError(c, 17), kMaxRelativeError) << "input channels " << in;
  }
  c.a_channels = 16;
  c.b_channels = 5;
  EXPECT_LE(convError(c, 20), kMaxRelativeError);
}

TEST_F(VkUNetOps, Conv3x3OneVoxelEdges) {
  ConvCase c;
  c.a_channels = 5;
  c.out_channels = 7;
  for (auto edges : {std::array<int, 3>{1, 1, 1}, {1, 5, 1}, {1, 1, 7}, {6, 1, 3}}) {
    c.depth = edges[0];
    c.height = edges[1];
    c.width = edges[2];
    EXPECT_LE(convError(c, 4), kMaxRelativeError) << edges[0] << "x" << edges[1] << "x" << edges[2];
  }
}

TEST_F(VkUNetOps, Conv3x3ResidualAfterReLU) {
  ConvCase c;
  c.a_channels = 13;
  c.out_channels = 13;
  c.residual = true;
  EXPECT_LE(convError(c, 5), kMaxRelativeError);
}

TEST_F(VkUNetOps, Conv3x3SigmoidEpilogue) {
  ConvCase c;
  c.a_channels = 5;
  c.out_channels = 3;
  c.activation = ops::Epilogue::Sigmoid;
  EXPECT_LE(convError(c, 6), kMaxRelativeError);
}

TEST_F(VkUNetOps, Conv3x3ConcatenatedInputs) {
  ConvCase c;
  c.a_channels = 5;  // B's channels start inside A's last pack in NCDHW, not in pack4
  c.b_channels = 3;
  c.out_channels = 6;
  EXPECT_LE(convError(c, 7), kMaxRelativeError);
  c.a_channels = 8;
  c.b_channels = 13;
  c.residual = true;
  c.out_channels = 8;
  EXPECT_LE(convError(c, 8), kMaxRelativeError);
}

TEST_F(VkUNetOps, Conv3x3UpsampledInput) {
  ConvCase c;
  c.a_channels = 5;
  c.out_channels = 6;
  c.depth = 10;
  c.height = 8;
  c.width = 6;
  c.upsampled = true;
  // Even tiles fold the upsample into per-parity 2x2x2 kernels, odd ones read A at index >> 1.
  for (int v : {2, 1, 3, 4}) {
    c.voxels_per_lane = v;
    EXPECT_LE(convError(c, 9), kMaxRelativeError) << "voxels/lane " << v;
  }
  c.depth = c.height = c.width = 2;
  c.voxels_per_lane = 2;
  EXPECT_LE(convError(c, 10), kMaxRelativeError);
  // Folded A next to a full-resolution B, several packs and groups, a partial last tile.
  c.depth = 4;
  c.height = 6;
  c.width = 10;
  c.a_channels = 9;
  c.b_channels = 6;
  c.out_channels = 16;
  c.residual = true;
  c.voxels_per_lane = 4;
  c.packs_per_lane = 2;
  EXPECT_LE(convError(c, 19), kMaxRelativeError);
}

TEST_F(VkUNetOps, ProductionTiles) {
  ConvCase c;
  c.voxels_per_lane = c.packs_per_lane = 0;
  c.depth = 6;
  c.height = 5;
  c.width = 40;  // the default 32-voxel tiles: one full, one partial
  c.a_channels = 13;
  c.b_channels = 5;
  c.out_channels = 16;
  c.residual = true;
  EXPECT_LE(convError(c, 18), kMaxRelativeError);
}

TEST_F(VkUNetOps, Conv1x1) {
  ConvCase c;
  c.kernel = 1;
  c.a_channels = 13;
  c.out_channels = 3;
  c.activation = ops::Epilogue::None;
  EXPECT_LE(convError(c, 11), kMaxRelativeError);
  c.a_channels = 4;
  c.out_channels = 16;
  c.activation = ops::Epilogue::ReLU;
  EXPECT_LE(convError(c, 12), kMaxRelativeError);
}

TEST_F(VkUNetOps, ConvBatchOfSamples) {
  ConvCase c;
  c.a_channels = 5;
  c.b_channels = 4;
  c.out_channels = 9;
  c.depth = 4;
  c.height = 3;
  c.width = 6;
  c.residual = true;
  c.batch = 3;
  EXPECT_LE(convError(c, 13), kMaxRelativeError);
}

// Many input packs (weights of one output group over 64 KiB) and many output groups.
TEST_F(VkUNetOps, ConvManyChannels) {
  ConvCase c;
  c.depth = 3;
  c.height = 4;
  c.width = 5;
  c.a_channels = 80;
  c.out_channels = 8;
  EXPECT_LE(convError(c, 14), kMaxRelativeError);
  c.a_channels = 16;
  c.out_channels = 64;
  EXPECT_LE(convError(c, 15), kMaxRelativeError);
}

TEST_F(VkUNetOps, ConvRejectsMismatchedShapes) {
  Arena weights(context(), MemoryClass::Weights);
  const net::ConvLayer layer = nvd::testing::randomConv(5, 4, 3, 16);
  ops::Conv3dSpec spec;
  spec.depth = spec.height = spec.width = 4;
  spec.a_channels = 4;
  EXPECT_THROW(ops::Conv3dOp op(context(), weights, layer, spec), nvd::Error);
  spec.a_channels = 5;
  spec.a_upsampled = true;
  spec.width = 5;
  EXPECT_THROW(ops::Conv3dOp op(context(), weights, layer, spec), nvd::Error);
}

TEST_F(VkUNetOps, MaxPool) {
  for (auto shape : {std::array<int, 4>{13, 10, 8, 6}, {3, 2, 2, 2}, {5, 4, 2, 6}}) {
    const int batch = 2;
    std::vector<net::Volume> inputs;
    std::vector<float> expected;
    for (int n = 0; n < batch; ++n) {
      inputs.push_back(nvd::testing::randomVolume(shape[0], shape[1], shape[2], shape[3], 20 + uint32_t(n)));
      const net::Volume out = net::maxPool2(inputs.back());
      expected.insert(expected.end(), out.data.begin(), out.data.end());
    }
    Arena activations(context(), MemoryClass::Activations);
    ops::MaxPoolOp op(context(), {shape[0], shape[1], shape[2], shape[3]});
    const Buffer& in = uploadPacked(context(), activations, inputs);
    const Buffer& out = activations.allocate(op.outputShape().bytesPerSample() * batch);
    Recorder rec(context());
    op.record(rec, in, out, batch, "pool");
    rec.submitAndWait();
    EXPECT_EQ(nvd::testing::maxRelativeError(downloadUnpacked(context(), out, op.outputShape(), batch), expected), 0.0);
  }
  EXPECT_THROW(ops::MaxPoolOp op(context(), ops::PackedShape{4, 3, 2, 2}), nvd::Error);
}

TEST(VkUNetPacking, RoundTripsAndZeroesPadding) {
  const ops::PackedShape shape{5, 2, 3, 1};
  std::vector<float> ncdhw(30);
  nvd::testing::fillRandom(ncdhw, 30);
  std::vector<float> packed(shape.floatsPerSample(), 7.f), back(30);
  ops::packNcdhw(ncdhw.data(), shape, packed.data());
  EXPECT_EQ(packed.size(), 2u * 6u * 4u);
  EXPECT_EQ(packed[(1 * 6 + 2) * 4 + 0], ncdhw[4 * 6 + 2]);  // channel 4 voxel 2: pack 1 lane 0
  EXPECT_EQ(packed[(1 * 6 + 2) * 4 + 3], 0.f);
  ops::unpackNcdhw(packed.data(), shape, back.data());
  EXPECT_EQ(back, ncdhw);
}
