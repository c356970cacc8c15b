#include "engine/ops/conv3d_op.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::gpu::ops {

namespace {

constexpr VkDeviceSize kUniformWeightBytes = 65536;  // unet_conv3d_ubo's uniform block: vec4[4096]
constexpr VkDeviceSize kSliceUniformBytes = 1728 * 16;  // unet_conv3d_slice's block: vec4[4 * 27 * 4 * 4]
constexpr uint32_t kPerPackMinLanes = 512;              // lanes per sample: 8 workgroups of 64

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
  return alignment ? (value + alignment - 1) / alignment * alignment : value;
}

int largestDivisorAtMost(int value, int limit) {
  for (int d = std::min(value, limit); d > 1; --d)
    if (value % d == 0) return d;
  return 1;
}

}  // namespace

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

  const int a_packs = (spec.a_channels + 3) / 4, b_packs = (spec.b_channels + 3) / 4;
  const int in_packs = a_packs + b_packs, out_packs = (out_channels_ + 3) / 4;
  const int taps = kernel_ * kernel_ * kernel_;

  // Weights of output group g and input pack c: [tap][pack in group][input lane j] vec4 over
  // the 4 output channels, i.e. one mat4 (columns j) per (tap, output pack). In the one-
  // dispatch shaders the packs of a group follow each other; in per-pack mode each (g, c)
  // slice is a uniform binding of its own and starts at a binding-offset alignment.
  const DeviceInfo& info = ctx_.info();
  const VkDeviceSize alignment =
      std::max<VkDeviceSize>({16, info.min_uniform_buffer_offset_alignment, info.min_storage_buffer_offset_alignment});
  const bool uniform_ok = info.max_uniform_buffer_range >= kUniformWeightBytes;
  // Per-pack dispatches pay off where each still has enough workgroups for every CPU thread.
  // Their tile is larger (measured on lavapipe, 32->32 at 32^3, GFLOP per CPU second:
  // 4x2 9.2, 8x2 13.4, 16x2 15.1, 8x4 15.3): weight loads are cheap there, so the per-lane
  // loads of the input rows and of the partial sums are what a bigger tile saves.
  per_pack_ = spec.per_pack_dispatch >= 0
                  ? spec.per_pack_dispatch == 1
                  : uniform_ok && size_t(spec.depth) * spec.height * ((spec.width + 7) / 8) >= kPerPackMinLanes;
  // One-dispatch mode (small edges; e.g. 64->64 at 8^3, batch 4: 4x2 9.5, 8x2 14.7, 8x4 10.1).
  const int default_voxels = 8, default_packs = per_pack_ ? 4 : 2;
  voxels_per_lane_ = spec.voxels_per_lane > 0 ? spec.voxels_per_lane : std::min(default_voxels, spec.width);
  packs_per_lane_ = largestDivisorAtMost(out_packs, spec.packs_per_lane > 0 ? spec.packs_per_lane : default_packs);
  const int groups = out_packs / packs_per_lane_;
  const uint32_t tiles_w = uint32_t((spec.width + voxels_per_lane_ - 1) / voxels_per_lane_);
  const uint32_t lanes = uint32_t(spec.depth) * uint32_t(spec.height) * tiles_w;
  if (per_pack_ && (!uniform_ok || packs_per_lane_ > 4))
    throw Error(what + ": per-pack dispatch needs 64 KiB uniform buffers and at most 4 packs per lane");
  const VkDeviceSize slice_bytes = VkDeviceSize(taps) * packs_per_lane_ * 64;
  const VkDeviceSize slice_stride = per_pack_ ? alignUp(slice_bytes, alignment) : slice_bytes;
  const VkDeviceSize stride_bytes = alignUp(slice_stride * in_packs, alignment);  // per group
  const size_t stride_floats = size_t(stride_bytes / 4), slice_floats = size_t(slice_stride / 4);
  std::vector<float> packed(stride_floats * size_t(groups), 0.f);
  for (int o = 0; o < out_channels_; ++o) {
    const int g = (o / 4) / packs_per_lane_, p = (o / 4) % packs_per_lane_, r = o % 4;
    for (int i = 0; i < in_channels_; ++i) {
      const bool from_a = i < spec.a_channels;
      const int c = from_a ? i / 4 : a_packs + (i - spec.a_channels) / 4;
      const int j = from_a ? i % 4 : (i - spec.a_channels) % 4;
      for (int t = 0; t < taps; ++t) {
        const size_t vec = (size_t(t) * packs_per_lane_ + p) * 4 + j;
        packed[size_t(g) * stride_floats + size_t(c) * slice_floats + vec * 4 + r] =
            layer.weight[(size_t(o) * in_channels_ + i) * taps + t];
      }
    }
  }
  uniform_weights_ = per_pack_ || (uniform_ok && stride_bytes <= kUniformWeightBytes);
  // Uniform blocks have a fixed declared size, so every binding gets that much behind it.
  const VkDeviceSize tail = per_pack_ ? kSliceUniformBytes : uniform_weights_ ? kUniformWeightBytes : 0;
  const VkDeviceSize weight_bytes = stride_bytes * groups + tail;
  const Buffer& weights = weight_arena.allocate(weight_bytes);
  upload(ctx_, weights, packed.data(), packed.size() * sizeof(float));

  std::vector<float> bias(size_t(out_packs) * 4, 0.f);
  std::copy(layer.bias.begin(), layer.bias.end(), bias.begin());
  bias_ = &weight_arena.allocate(bias.size() * sizeof(float));
  upload(ctx_, *bias_, bias.data(), bias.size() * sizeof(float));
  dummy_ = &weight_arena.allocate(16);

  local_size_ = std::min<uint32_t>(64, (lanes + 7) / 8 * 8);
  groups_x_ = (lanes + local_size_ - 1) / local_size_;
  const uint32_t activation = spec.activation == Epilogue::ReLU ? 1 : spec.activation == Epilogue::Sigmoid ? 2 : 0;
  const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;

  if (per_pack_) {
    // Several packs per dispatch would halve the partial-sum traffic, but measured on
    // lavapipe (32->32 at 32^3, 8x4 tile) 2 and 4 packs ran slower than 1 (longer unrolled
    // code), so 1 is the default and the others stay selectable for other devices.
    auto packsPerDispatch = [&](int packs) { return spec.packs_per_dispatch > 0 ? spec.packs_per_dispatch : 1; };
    auto slicePipeline = [&](int packs, bool upsampled) -> const Pipeline& {
      PipelineDesc desc;
      desc.shader = "unet_conv3d_slice";
      desc.spec = {local_size_,          uint32_t(spec.depth),       uint32_t(spec.height),
                   uint32_t(spec.width), uint32_t(kernel_),          uint32_t(packs),
                   upsampled ? 1u : 0u,  uint32_t(out_packs),        uint32_t(packs_per_lane_),
                   uint32_t(voxels_per_lane_), activation,           spec.residual ? 1u : 0u,
                   uint32_t(packsPerDispatch(packs)), uint32_t(slice_stride / 16)};
      desc.bindings = {storage, uniform, storage, storage, storage};
      desc.push_constant_bytes = 12;
      return ctx_.pipeline(desc);
    };
    const int a_step = packsPerDispatch(a_packs), b_step = b_packs ? packsPerDispatch(b_packs) : 1;
    if (a_step < 1 || a_step > 4 || a_packs % a_step || b_step < 1 || b_step > 4 || b_packs % b_step)
      throw Error(what + ": packs per dispatch must be 1..4 and divide each input's packs");
    const Pipeline& a_pipeline = slicePipeline(a_packs, spec.a_upsampled);
    const Pipeline* b_pipeline = b_packs ? &slicePipeline(b_packs, false) : nullptr;
    for (int c = 0; c < in_packs;) {
      const bool from_b = c >= a_packs;
      const int step = from_b ? b_step : a_step;
      for (int g = 0; g < groups; ++g) {
        Part part;
        part.from_b = from_b;
        part.pipeline = from_b ? b_pipeline : &a_pipeline;
        part.push[0] = uint32_t(g);
        part.push[1] = uint32_t(from_b ? c - a_packs : c);
        part.push[2] = (c == 0 ? 1u : 0u) | (c + step == in_packs ? 2u : 0u);
        part.weights = BufferRange(weights, g * stride_bytes + c * slice_stride, kSliceUniformBytes);
        parts_.push_back(part);
      }
      c += step;
    }
    return;
  }

  PipelineDesc desc;
  desc.shader = uniform_weights_ ? "unet_conv3d_ubo" : "unet_conv3d_ssbo";
  desc.spec = {local_size_,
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
               spec.residual ? 1u : 0u,
               uint32_t(stride_bytes / 16)};
  desc.bindings = {storage, storage, uniform_weights_ ? uniform : storage, storage, storage, storage};
  desc.push_constant_bytes = 4;
  const Pipeline& pipeline = ctx_.pipeline(desc);
  if (uniform_weights_) {
    const uint32_t per_binding = uint32_t(kUniformWeightBytes / stride_bytes);
    for (uint32_t g = 0; g < uint32_t(groups); g += per_binding) {
      Part part;
      part.pipeline = &pipeline;
      part.push[0] = g;
      part.groups = std::min<uint32_t>(per_binding, uint32_t(groups) - g);
      part.weights = BufferRange(weights, g * stride_bytes, kUniformWeightBytes);
      parts_.push_back(part);
    }
  } else {
    if (weight_bytes > info.max_storage_buffer_range) throw Error(what + ": weights exceed the storage buffer range");
    Part part;
    part.pipeline = &pipeline;
    part.groups = uint32_t(groups);
    part.weights = BufferRange(weights);
    parts_.push_back(part);
  }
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
  for (const Part& part : parts_) {
    if (per_pack_) {
      const BufferRange& input = part.from_b ? io.b : io.a;
      recorder.dispatch(*part.pipeline,
                        {{input, Access::Read},
                         {part.weights, Access::Read},
                         {*bias_, Access::Read},
                         {residual, Access::Read},
                         {io.output, part.push[2] & 1u ? Access::Write : Access::ReadWrite}},
                        part.push, 12, groups_x_, 1, batch, label.c_str());
    } else {
      recorder.dispatch(*part.pipeline,
                        {{io.a, Access::Read},
                         {b, Access::Read},
                         {part.weights, Access::Read},
                         {*bias_, Access::Read},
                         {residual, Access::Read},
                         {io.output, Access::Write}},
                        part.push, 4, groups_x_, part.groups, batch, label.c_str());
    }
  }
}

}  // namespace nvd::gpu::ops
