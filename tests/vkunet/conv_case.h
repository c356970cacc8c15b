#pragma once
// Shared pieces of the direct and Winograd conv op tests: a case's random inputs and CPU
// reference output, its Conv3dSpec, and packed upload / unpacked download of samples.
#include <cstdint>
#include <vector>

#include "engine/memory.h"
#include "engine/ops/conv3d_op.h"
#include "engine/ops/packed_tensor.h"
#include "net/cpu_ops.h"
#include "tests/vkunet/compare.h"

namespace nvd::testing {

// Packs `samples` into one buffer of consecutive pack4 samples.
inline const gpu::Buffer& uploadPacked(gpu::Context& ctx, gpu::Arena& arena, const std::vector<net::Volume>& samples) {
  const gpu::ops::PackedShape shape{samples[0].channels, samples[0].depth, samples[0].height, samples[0].width};
  std::vector<float> packed(shape.floatsPerSample() * samples.size());
  for (size_t n = 0; n < samples.size(); ++n)
    gpu::ops::packNcdhw(samples[n].data.data(), shape, packed.data() + n * shape.floatsPerSample());
  const gpu::Buffer& b = arena.allocate(packed.size() * sizeof(float));
  gpu::upload(ctx, b, packed.data(), packed.size() * sizeof(float));
  return b;
}

// Reads `batch` packed samples back as NCDHW; `fill` is the value of anything not unpacked.
inline std::vector<float> downloadUnpacked(gpu::Context& ctx, const gpu::Buffer& buffer,
                                           const gpu::ops::PackedShape& shape, int batch, float fill = 0.f) {
  std::vector<float> packed(shape.floatsPerSample() * size_t(batch));
  std::vector<float> out(size_t(shape.channels) * shape.voxels() * batch, fill);
  gpu::download(ctx, buffer, packed.data(), packed.size() * sizeof(float));
  for (int n = 0; n < batch; ++n)
    gpu::ops::unpackNcdhw(packed.data() + n * shape.floatsPerSample(), shape,
                          out.data() + size_t(n) * shape.channels * shape.voxels());
  return out;
}

// A conv case's per-sample inputs and the CPU reference output of all samples.
struct ConvInputs {
  std::vector<net::Volume> a, b, residual;
  std::vector<float> expected;
};

// `Case` has a_channels, b_channels, out_channels, depth, height, width (output edges),
// upsampled, residual, activation and batch. Sample n draws from seed * 100 + n * 7.
template <class Case>
ConvInputs makeConvInputs(const Case& c, const net::ConvLayer& layer, uint32_t seed) {
  const int s = c.upsampled ? 2 : 1;
  ConvInputs in;
  for (int n = 0; n < c.batch; ++n) {
    const uint32_t sample_seed = seed * 100 + uint32_t(n) * 7;
    in.a.push_back(randomVolume(c.a_channels, c.depth / s, c.height / s, c.width / s, sample_seed + 1));
    net::Volume input = c.upsampled ? net::upsampleNearest2(in.a.back()) : in.a.back();
    if (c.b_channels) {
      in.b.push_back(randomVolume(c.b_channels, c.depth, c.height, c.width, sample_seed + 2));
      input = net::concatChannels(input, in.b.back());
    }
    if (c.residual)
      in.residual.push_back(randomVolume(c.out_channels, c.depth, c.height, c.width, sample_seed + 3));
    const net::Activation act =
        c.activation == gpu::ops::Epilogue::ReLU ? net::Activation::ReLU : net::Activation::None;
    net::Volume out = net::conv3d(input, layer, act, c.residual ? &in.residual.back() : nullptr);
    if (c.activation == gpu::ops::Epilogue::Sigmoid)
      for (float& v : out.data) v = net::sigmoid(v);
    in.expected.insert(in.expected.end(), out.data.begin(), out.data.end());
  }
  return in;
}

// The spec fields every conv case has (shape, inputs, fusions, packs_per_lane).
template <class Case>
gpu::ops::Conv3dSpec convSpec(const Case& c) {
  gpu::ops::Conv3dSpec spec;
  spec.depth = c.depth;
  spec.height = c.height;
  spec.width = c.width;
  spec.a_channels = c.a_channels;
  spec.a_upsampled = c.upsampled;
  spec.b_channels = c.b_channels;
  spec.activation = c.activation;
  spec.residual = c.residual;
  spec.packs_per_lane = c.packs_per_lane;
  return spec;
}

// Uploads a, then b and residual where used, into `arena`; the output is left to the caller.
inline gpu::ops::Conv3dIo uploadConvInputs(gpu::Context& ctx, gpu::Arena& arena, const ConvInputs& in) {
  gpu::ops::Conv3dIo io;
  io.a = uploadPacked(ctx, arena, in.a);
  if (!in.b.empty()) io.b = uploadPacked(ctx, arena, in.b);
  if (!in.residual.empty()) io.residual = uploadPacked(ctx, arena, in.residual);
  return io;
}

}  // namespace nvd::testing
