#include "engine/ops/conv3d_op.h"

#include <algorithm>

#include "core/error.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::gpu::ops {

Conv3dOp::Conv3dOp(Context& context, Arena& weight_arena, const net::ConvLayer& layer, const Conv3dSpec& spec)
    : ctx_(context), spec_(spec), kernel_(layer.kernel), in_channels_(layer.in_channels),
      out_channels_(layer.out_channels) {
  const std::string what = "conv " + layer.name;
  if (kernel_ != 1 && kernel_ != 3) throw Error(what + ": kernel " + std::to_string(kernel_) + " is not 1 or 3");
  if (spec.depth < 1 || spec.height < 1 || spec.width < 1)
    throw Error(what + ": empty output size");
  if (spec.a_channels < 1 || spec.b_channels < 0 || spec.a_channels + spec.b_channels != in_channels_)
    throw Error(what + ": inputs with " + std::to_string(spec.a_channels) + "+" + std::to_string(spec.b_channels) +
                " channels do not match the layer's " + std::to_string(in_channels_));
  if (spec.a_upsampled && (spec.depth % 2 || spec.height % 2 || spec.width % 2))
    throw Error(what + ": an upsampled input needs even output edges");
  if (layer.weight.size() != size_t(out_channels_) * in_channels_ * kernel_ * kernel_ * kernel_ ||
      layer.bias.size() != size_t(out_channels_))
    throw Error(what + ": weight or bias size does not match its shape");
  const DeviceInfo& info = ctx_.info();
  const uint32_t subgroup = std::max<uint32_t>(1, info.subgroup_size);

  const int a_packs = (spec.a_channels + 3) / 4, b_packs = (spec.b_channels + 3) / 4;
  const int out_packs = (out_channels_ + 3) / 4;
  const int taps = kernel_ * kernel_ * kernel_;

  // Default tile 32 voxels x 4 packs (at most the width and a divisor of the packs): on
  // lavapipe, whole base-16 net at batch 4 (`nvd-bench unet-layers --voxels-per-lane V
  // --packs-per-lane P`, 3 alternating runs), seconds per patch: 16x2 0.193-0.225, 32x2
  // 0.186-0.193, 32x4 0.179-0.189; 32x4 costs ~4 s of pipeline JIT against 1.6 s.
  voxels_per_lane_ = std::min(spec.voxels_per_lane > 0 ? spec.voxels_per_lane : 32, spec.width);
  packs_per_lane_ = largestDivisorAtMost(out_packs, spec.packs_per_lane > 0 ? spec.packs_per_lane : 4);
  const int groups = out_packs / packs_per_lane_;

  // Weights, per output group g (see shaders/unet_conv3d.comp): A's then B's, each input pack
  // in [kd][kh] rows of [kw][pack p][input lane j] vec4 over the pack's 4 output channels;
  // A upsampled (3x3x3, even tile) instead in [parity][pack][dz][dy] rows of 4 folded terms.
  const bool folded_upsample = spec.a_upsampled && kernel_ == 3 && voxels_per_lane_ % 2 == 0;
  const int row_stride = kernel_ * packs_per_lane_ * 4, folded_row_stride = 4 * packs_per_lane_ * 4;
  const size_t a_weights = folded_upsample ? size_t(16) * a_packs * folded_row_stride
                                           : size_t(a_packs) * kernel_ * kernel_ * row_stride;
  const size_t group_stride = a_weights + size_t(b_packs) * kernel_ * kernel_ * row_stride;
  // Taps of one axis that land on coarse offset `offset` (0: lower, 1: upper) for an output
  // of parity `parity` under nearest 2x upsampling.
  auto foldedTaps = [](int parity, int offset, int tap) {
    return parity == 0 ? (offset == 0 ? tap == 0 : tap >= 1) : (offset == 0 ? tap <= 1 : tap == 2);
  };
  std::vector<float> packed(group_stride * groups * 4, 0.f);
  for (int o = 0; o < out_channels_; ++o) {
    const int g = (o / 4) / packs_per_lane_, p = (o / 4) % packs_per_lane_, r = o % 4;
    for (int i = 0; i < in_channels_; ++i) {
      const bool from_a = i < spec.a_channels;
      const int c = from_a ? i / 4 : (i - spec.a_channels) / 4;  // pack within its tensor
      const int j = from_a ? i % 4 : (i - spec.a_channels) % 4;
      const float* w = &layer.weight[(size_t(o) * in_channels_ + i) * taps];
      const size_t lane = size_t(g) * group_stride + size_t(p) * 4 + j;
      if (from_a && folded_upsample) {
        for (int parity = 0; parity < 4; ++parity)
          for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy)
              for (int term = 0; term < 4; ++term) {
                double sum = 0.0;
                for (int kd = 0; kd < 3; ++kd)
                  for (int kh = 0; kh < 3; ++kh)
                    for (int kw = 0; kw < 3; ++kw)
                      if (foldedTaps(parity >> 1, dz, kd) && foldedTaps(parity & 1, dy, kh) &&
                          foldedTaps(term >> 1, term & 1, kw))
                        sum += w[(kd * 3 + kh) * 3 + kw];
                const size_t row = ((size_t(parity) * a_packs + c) * 2 + dz) * 2 + dy;
                packed[(lane + row * folded_row_stride + size_t(term) * packs_per_lane_ * 4) * 4 + r] = float(sum);
              }
        continue;
      }
      const size_t base = lane + (from_a ? 0 : a_weights) + size_t(c) * kernel_ * kernel_ * row_stride;
      for (int t = 0; t < taps; ++t) {
        const int kw = t % kernel_, row = t / kernel_;  // row = kd * K + kh
        packed[(base + size_t(row) * row_stride + size_t(kw) * packs_per_lane_ * 4) * 4 + r] = w[t];
      }
    }
  }
  weights_ = &weight_arena.allocate(packed.size() * sizeof(float));
  upload(ctx_, *weights_, packed.data(), packed.size() * sizeof(float));

  std::vector<float> bias(size_t(out_packs) * 4, 0.f);
  std::copy(layer.bias.begin(), layer.bias.end(), bias.begin());
  bias_ = &weight_arena.allocate(bias.size() * sizeof(float));
  upload(ctx_, *bias_, bias.data(), bias.size() * sizeof(float));
  dummy_ = &weight_arena.allocate(16);

  const uint32_t tiles_w = uint32_t((spec.width + voxels_per_lane_ - 1) / voxels_per_lane_);
  const uint32_t lanes = uint32_t(spec.depth) * uint32_t(spec.height) * tiles_w;
  const uint32_t local_size =
      std::min<uint32_t>(std::max<uint32_t>(64, subgroup) / subgroup * subgroup, (lanes + subgroup - 1) / subgroup * subgroup);
  groups_x_ = (lanes + local_size - 1) / local_size;
  groups_y_ = uint32_t(groups);

  const uint32_t activation = spec.activation == Epilogue::ReLU ? 1 : spec.activation == Epilogue::Sigmoid ? 2 : 0;
  PipelineDesc desc;
  desc.shader = "unet_conv3d";
  desc.spec = {local_size,
               uint32_t(spec.depth),
               uint32_t(spec.height),
               uint32_t(spec.width),
               uint32_t(kernel_),
               uint32_t(a_packs),
               uint32_t(b_packs),
               spec.a_upsampled ? 1u : 0u,
               uint32_t(out_packs),
               uint32_t(packs_per_lane_),
               uint32_t(voxels_per_lane_),
               activation,
               spec.residual ? 1u : 0u};
  const VkDescriptorType texels = VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  desc.bindings = {texels, texels, texels, storage, storage, storage};
  pipeline_ = &ctx_.pipeline(desc);
}

int largestDivisorAtMost(int value, int limit) {
  for (int d = std::min(value, limit); d > 1; --d)
    if (value % d == 0) return d;
  return 1;
}

PackedShape Conv3dOp::aShape() const { return spec_.aShape(); }
PackedShape Conv3dOp::bShape() const { return spec_.bShape(); }
PackedShape Conv3dOp::outputShape() const { return spec_.outputShape(out_channels_); }

double Conv3dOp::flopPerSample() const {
  return 2.0 * in_channels_ * out_channels_ * kernel_ * kernel_ * kernel_ * double(outputShape().voxels());
}

void Conv3dOp::record(Recorder& recorder, const Conv3dIo& io, uint32_t batch, const std::string& label) const {
  auto check = [&](const BufferRange& r, const PackedShape& shape, const char* name) {
    if (!r.buffer) throw Error("conv " + label + ": no " + name + " buffer");
    const VkDeviceSize range = r.range == VK_WHOLE_SIZE ? r.buffer->size - r.offset : r.range;
    if (range < shape.bytesPerSample() * batch)
      throw Error("conv " + label + ": " + name + " buffer is smaller than " + std::to_string(batch) + " samples");
  };
  check(io.a, aShape(), "input");
  if (spec_.b_channels) check(io.b, bShape(), "second input");
  if (spec_.residual) check(io.residual, outputShape(), "residual");
  check(io.output, outputShape(), "output");
  const BufferRange b = spec_.b_channels ? io.b : BufferRange(*dummy_);
  const BufferRange residual = spec_.residual ? io.residual : BufferRange(*dummy_);
  recorder.dispatch(*pipeline_,
                    {{io.a, Access::Read},
                     {b, Access::Read},
                     {*weights_, Access::Read},
                     {*bias_, Access::Read},
                     {residual, Access::Read},
                     {io.output, Access::Write}},
                    nullptr, 0, groups_x_, groups_y_, batch, label.c_str());
}

}  // namespace nvd::gpu::ops
