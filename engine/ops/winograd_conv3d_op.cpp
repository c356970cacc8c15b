#include "engine/ops/winograd_conv3d_op.h"

#include <algorithm>

#include "core/error.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::gpu::ops {

namespace {

constexpr int kPoints = 216;  // 6x6x6 transform-domain points per tile
constexpr uint32_t kLocalSize = 64;

uint32_t groupsFor(uint32_t lanes, uint32_t local_size = kLocalSize) { return (lanes + local_size - 1) / local_size; }

// Row pitch (texels) of the [point][pack][tile] products, at least `tiles`. A lane of the
// output transform reads its tile's 216 points one row group (packs rows) apart; with a
// power-of-two distance all 216 would fall into one cache set and evict each other. So pick
// the pitch, among the next 64, whose 216 addresses cover the most 64-byte sets of a 4 KiB
// way.
uint32_t spreadPitch(uint32_t tiles, int packs) {
  uint32_t best = tiles;
  int best_sets = -1;
  for (uint32_t pitch = tiles; pitch < tiles + 64; ++pitch) {
    const uint64_t step = uint64_t(pitch) * uint64_t(packs) * 16;
    bool used[64] = {};
    int sets = 0;
    for (uint64_t q = 0; q < uint64_t(kPoints); ++q) {
      const size_t set = size_t((q * step / 64) % 64);
      sets += used[set] ? 0 : 1;
      used[set] = true;
    }
    if (sets > best_sets) {
      best_sets = sets;
      best = pitch;
    }
  }
  return best;
}

}  // namespace

void winogradTransformKernel(const float* g, float* u) {
  // G of points 0, 1, -1, 2, -1/2, infinity; each row divided by the integer scale that
  // unet_winograd_input.comp's B^T row carries.
  static const double G[6][3] = {{1.0 / 2, 0, 0},
                                 {1.0 / 6, 1.0 / 6, 1.0 / 6},
                                 {1.0 / 6, -1.0 / 6, 1.0 / 6},
                                 {1.0 / 30, 1.0 / 15, 2.0 / 15},
                                 {16.0 / 15, -8.0 / 15, 4.0 / 15},
                                 {0, 0, 1.0 / 2}};
  double along_w[3][3][6], along_h[3][6][6];
  for (int kd = 0; kd < 3; ++kd)
    for (int kh = 0; kh < 3; ++kh)
      for (int c = 0; c < 6; ++c) {
        double s = 0;
        for (int kw = 0; kw < 3; ++kw) s += G[c][kw] * g[(kd * 3 + kh) * 3 + kw];
        along_w[kd][kh][c] = s;
      }
  for (int kd = 0; kd < 3; ++kd)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c) {
        double s = 0;
        for (int kh = 0; kh < 3; ++kh) s += G[b][kh] * along_w[kd][kh][c];
        along_h[kd][b][c] = s;
      }
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c) {
        double s = 0;
        for (int kd = 0; kd < 3; ++kd) s += G[a][kd] * along_h[kd][b][c];
        u[(a * 6 + b) * 6 + c] = float(s);
      }
}

WinogradConv3dOp::WinogradConv3dOp(Context& context, Arena& weight_arena, const net::ConvLayer& layer,
                                   const Conv3dSpec& spec, int tiles_per_lane, bool wide_stores)
    : ctx_(context), spec_(spec), in_channels_(layer.in_channels), out_channels_(layer.out_channels) {
  const std::string what = "winograd conv " + layer.name;
  if (!supports(layer, spec))
    throw Error(what + ": needs kernel 3 (got " + std::to_string(layer.kernel) + ") and an input not read upsampled");
  if (spec.depth < 1 || spec.height < 1 || spec.width < 1) throw Error(what + ": empty output size");
  if (spec.a_channels < 1 || spec.b_channels < 0 || spec.a_channels + spec.b_channels != in_channels_)
    throw Error(what + ": inputs with " + std::to_string(spec.a_channels) + "+" + std::to_string(spec.b_channels) +
                " channels do not match the layer's " + std::to_string(in_channels_));
  if (layer.weight.size() != size_t(out_channels_) * in_channels_ * 27 || layer.bias.size() != size_t(out_channels_))
    throw Error(what + ": weight or bias size does not match its shape");
  if (spec.packs_per_lane < 0 || spec.packs_per_lane > 8) throw Error(what + ": packs per lane must be 0..8");
  if (tiles_per_lane < 0 || tiles_per_lane > 64) throw Error(what + ": tiles per lane must be 0..64");

  a_packs_ = (spec.a_channels + 3) / 4;
  b_packs_ = (spec.b_channels + 3) / 4;
  out_packs_ = (out_channels_ + 3) / 4;
  const int in_packs = a_packs_ + b_packs_;
  tiles_per_sample_ = uint32_t((spec.depth + 3) / 4) * uint32_t((spec.height + 3) / 4) * uint32_t((spec.width + 3) / 4);
  packs_per_lane_ = largestDivisorAtMost(out_packs_, spec.packs_per_lane > 0 ? spec.packs_per_lane : 4);
  // Default 32 tiles per GEMM lane (flat between 16 and 64 at 32^3 and 16^3 on lavapipe), but
  // at most 4 samples' tiles: at 4^3 a sample is one tile, and 32 would leave 7/8 of every
  // lane padding at batch 4.
  tiles_per_lane_ = tiles_per_lane > 0 ? tiles_per_lane : int(std::min<uint32_t>(32, 4 * tiles_per_sample_));
  const int groups = out_packs_ / packs_per_lane_;

  // [q][input pack c][group g][pack in group p][input lane j] vec4 over the 4 output channels.
  std::vector<float> packed(size_t(kPoints) * in_packs * out_packs_ * 16, 0.f);
  std::vector<float> u(kPoints);
  for (int o = 0; o < out_channels_; ++o) {
    const int g = (o / 4) / packs_per_lane_, p = (o / 4) % packs_per_lane_, r = o % 4;
    for (int i = 0; i < in_channels_; ++i) {
      const bool from_a = i < spec.a_channels;
      const int c = from_a ? i / 4 : a_packs_ + (i - spec.a_channels) / 4;
      const int j = from_a ? i % 4 : (i - spec.a_channels) % 4;
      winogradTransformKernel(&layer.weight[(size_t(o) * in_channels_ + i) * 27], u.data());
      for (int q = 0; q < kPoints; ++q) {
        const size_t texel = ((size_t(q) * in_packs + c) * groups + g) * packs_per_lane_ * 4 + size_t(p) * 4 + j;
        packed[texel * 4 + r] = u[size_t(q)];
      }
    }
  }
  weights_ = &weight_arena.allocate(packed.size() * sizeof(float));
  upload(ctx_, *weights_, packed.data(), packed.size() * sizeof(float));
  std::vector<float> bias(size_t(out_packs_) * 4, 0.f);
  std::copy(layer.bias.begin(), layer.bias.end(), bias.begin());
  bias_ = &weight_arena.allocate(bias.size() * sizeof(float));
  upload(ctx_, *bias_, bias.data(), bias.size() * sizeof(float));
  dummy_ = &weight_arena.allocate(16);

  wide_stores_ = wide_stores && ctx_.info().shader_int64;
  // The transforms' workgroups span the tiles of one sample: no wider than those (at 4^3 one).
  transform_local_size_ = std::min<uint32_t>(kLocalSize, (tiles_per_sample_ + 7) / 8 * 8);
  const std::string suffix = wide_stores_ ? "_wide" : "";
  // Shapes and channel counts go in push constants, the register tiles in specialization
  // constants: layers with the same tiles share pipelines (unet_winograd_input.glsl says why).
  PipelineDesc input;
  input.shader = "unet_winograd_input" + suffix;
  input.spec = {transform_local_size_};
  input.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  input.push_constant_bytes = 28;
  input_ = &ctx_.pipeline(input);

  PipelineDesc gemm;
  gemm.shader = "unet_winograd_gemm" + suffix;
  gemm.spec = {kLocalSize, uint32_t(tiles_per_lane_), uint32_t(packs_per_lane_)};
  gemm.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER,
                   VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  gemm.push_constant_bytes = 20;
  gemm_ = &ctx_.pipeline(gemm);

  const uint32_t activation = spec.activation == Epilogue::ReLU ? 1 : spec.activation == Epilogue::Sigmoid ? 2 : 0;
  PipelineDesc output;
  output.shader = "unet_winograd_output" + suffix;
  output.spec = {transform_local_size_, activation, spec.residual ? 1u : 0u};
  output.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                     VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  output.push_constant_bytes = 20;
  output_ = &ctx_.pipeline(output);
}

PackedShape WinogradConv3dOp::aShape() const { return spec_.aShape(); }
PackedShape WinogradConv3dOp::bShape() const { return spec_.bShape(); }
PackedShape WinogradConv3dOp::outputShape() const { return spec_.outputShape(out_channels_); }

double WinogradConv3dOp::flopPerSample() const {
  return 2.0 * in_channels_ * out_channels_ * 27 * double(outputShape().voxels());
}

uint32_t WinogradConv3dOp::paddedTiles(uint32_t batch) const {
  const uint32_t tiles = tiles_per_sample_ * batch, block = uint32_t(tiles_per_lane_);
  return (tiles + block - 1) / block * block;
}

uint32_t WinogradConv3dOp::productPitch(uint32_t batch) const { return spreadPitch(paddedTiles(batch), out_packs_); }

VkDeviceSize WinogradConv3dOp::transformedBytes(uint32_t batch) const {
  return VkDeviceSize(kPoints) * VkDeviceSize(a_packs_ + b_packs_) * paddedTiles(batch) * 16;
}

VkDeviceSize WinogradConv3dOp::productBytes(uint32_t batch) const {
  return VkDeviceSize(kPoints) * VkDeviceSize(out_packs_) * productPitch(batch) * 16;
}

void WinogradConv3dOp::record(Recorder& recorder, const Conv3dIo& io, const WinogradScratch& scratch, uint32_t batch,
                              const std::string& label) const {
  auto rangeOf = [](const BufferRange& r) { return r.range == VK_WHOLE_SIZE ? r.buffer->size - r.offset : r.range; };
  auto check = [&](const BufferRange& r, VkDeviceSize bytes, const char* name) {
    if (!r.buffer) throw Error("winograd conv " + label + ": no " + name + " buffer");
    if (rangeOf(r) < bytes)
      throw Error("winograd conv " + label + ": " + name + " buffer is smaller than " + std::to_string(batch) +
                  " samples need");
  };
  if (batch == 0) return;
  check(io.a, aShape().bytesPerSample() * batch, "input");
  if (spec_.b_channels) check(io.b, bShape().bytesPerSample() * batch, "second input");
  if (spec_.residual) check(io.residual, outputShape().bytesPerSample() * batch, "residual");
  check(io.output, outputShape().bytesPerSample() * batch, "output");
  check(scratch.transformed, transformedBytes(batch), "transformed scratch");
  check(scratch.products, productBytes(batch), "product scratch");
  const BufferRange transformed(*scratch.transformed.buffer, scratch.transformed.offset, transformedBytes(batch));
  const BufferRange products(*scratch.products.buffer, scratch.products.offset, productBytes(batch));

  // Stage labels "<label>/<stage>": profiles sum them per layer and can show the stages.
  const std::string input_label = label + "/input", gemm_label = label + "/gemm", output_label = label + "/output";
  const uint32_t m_pitch = productPitch(batch), in_packs = uint32_t(a_packs_ + b_packs_);
  const uint32_t d = uint32_t(spec_.depth), h = uint32_t(spec_.height), w = uint32_t(spec_.width);
  const uint32_t mr = uint32_t(tiles_per_lane_);
  const uint32_t a_push[7] = {uint32_t(a_packs_), 0, in_packs, d, h, w, mr};
  recorder.dispatch(*input_, {{io.a, Access::Read}, {transformed, Access::Write}}, a_push, sizeof a_push,
                    groupsFor(tiles_per_sample_, transform_local_size_), uint32_t(a_packs_), batch, input_label.c_str());
  if (b_packs_) {
    const uint32_t b_push[7] = {uint32_t(b_packs_), uint32_t(a_packs_), in_packs, d, h, w, mr};
    recorder.dispatch(*input_, {{io.b, Access::Read}, {transformed, Access::Write}}, b_push, sizeof b_push,
                      groupsFor(tiles_per_sample_, transform_local_size_), uint32_t(b_packs_), batch, input_label.c_str());
  }
  const uint32_t blocks = paddedTiles(batch) / uint32_t(tiles_per_lane_);
  const uint32_t gemm_push[5] = {m_pitch, blocks, tiles_per_sample_ * batch, in_packs, uint32_t(out_packs_)};
  recorder.dispatch(*gemm_, {{transformed, Access::Read}, {*weights_, Access::Read}, {products, Access::Write}},
                    gemm_push, sizeof gemm_push, groupsFor(blocks * kPoints), uint32_t(out_packs_ / packs_per_lane_), 1,
                    gemm_label.c_str());
  const BufferRange residual = spec_.residual ? io.residual : BufferRange(*dummy_);
  const uint32_t output_push[5] = {m_pitch, uint32_t(out_packs_), d, h, w};
  recorder.dispatch(*output_,
                    {{products, Access::Read}, {*bias_, Access::Read}, {residual, Access::Read}, {io.output, Access::Write}},
                    output_push, sizeof output_push, groupsFor(tiles_per_sample_, transform_local_size_), uint32_t(out_packs_),
                    batch, output_label.c_str());
}

}  // namespace nvd::gpu::ops
