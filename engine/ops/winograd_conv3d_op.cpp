#include "engine/ops/winograd_conv3d_op.h"

#include <algorithm>

#include "core/error.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::gpu::ops {

namespace {

constexpr int kPoints = 64;                               // 4x4x4 transform-domain points
constexpr int kMaxPacksPerLane = 4;                       // the shader's uniform block: vec4[64 x 4 x 4]
constexpr VkDeviceSize kSliceUniformBytes = VkDeviceSize(kPoints) * kMaxPacksPerLane * 4 * 16;

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
  return alignment ? (value + alignment - 1) / alignment * alignment : value;
}

int largestDivisorAtMost(int value, int limit) {
  for (int d = std::min(value, limit); d > 1; --d)
    if (value % d == 0) return d;
  return 1;
}

}  // namespace

void winogradTransformKernel(const float* g, float* u) {
  static const float G[4][3] = {{1.f, 0.f, 0.f}, {.5f, .5f, .5f}, {.5f, -.5f, .5f}, {0.f, 0.f, 1.f}};
  float along_w[3][3][4], along_h[3][4][4];
  for (int kd = 0; kd < 3; ++kd)
    for (int kh = 0; kh < 3; ++kh)
      for (int c = 0; c < 4; ++c) {
        float s = 0.f;
        for (int kw = 0; kw < 3; ++kw) s += G[c][kw] * g[(kd * 3 + kh) * 3 + kw];
        along_w[kd][kh][c] = s;
      }
  for (int kd = 0; kd < 3; ++kd)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        float s = 0.f;
        for (int kh = 0; kh < 3; ++kh) s += G[b][kh] * along_w[kd][kh][c];
        along_h[kd][b][c] = s;
      }
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        float s = 0.f;
        for (int kd = 0; kd < 3; ++kd) s += G[a][kd] * along_h[kd][b][c];
        u[(a * 4 + b) * 4 + c] = s;
      }
}

WinogradConv3dOp::WinogradConv3dOp(Context& context, Arena& weight_arena, const net::ConvLayer& layer,
                                   const Conv3dSpec& spec)
    : ctx_(context), spec_(spec), in_channels_(layer.in_channels), out_channels_(layer.out_channels) {
  const std::string what = "winograd conv " + layer.name;
  if (!supports(layer)) throw Error(what + ": kernel " + std::to_string(layer.kernel) + " is not 3");
  if (spec.depth < 1 || spec.height < 1 || spec.width < 1) throw Error(what + ": empty output size");
  if (spec.a_channels < 1 || spec.b_channels < 0 || spec.a_channels + spec.b_channels != in_channels_)
    throw Error(what + ": inputs with " + std::to_string(spec.a_channels) + "+" + std::to_string(spec.b_channels) +
                " channels do not match the layer's " + std::to_string(in_channels_));
  if (spec.a_upsampled && (spec.depth % 2 || spec.height % 2 || spec.width % 2))
    throw Error(what + ": an upsampled input needs even output edges");
  if (layer.weight.size() != size_t(out_channels_) * in_channels_ * 27 || layer.bias.size() != size_t(out_channels_))
    throw Error(what + ": weight or bias size does not match its shape");
  if (spec.packs_per_lane < 0 || spec.packs_per_lane > kMaxPacksPerLane)
    throw Error(what + ": packs per lane must be 0..4");
  const DeviceInfo& info = ctx_.info();
  if (info.max_uniform_buffer_range < kSliceUniformBytes) throw Error(what + ": needs 16 KiB uniform buffers");

  const int a_packs = (spec.a_channels + 3) / 4, b_packs = (spec.b_channels + 3) / 4;
  const int in_packs = a_packs + b_packs, out_packs = (out_channels_ + 3) / 4;
  // Default 1 output pack per lane: measured on lavapipe (base 16, edges >= 16, `nvd-bench
  // unet`) 1 pack ran 1.3x and 4 packs 1.8-2.3x slower than the direct path, so the larger
  // unrolled lane costs more than re-reading the input tile per output pack saves.
  packs_per_lane_ = largestDivisorAtMost(out_packs, spec.packs_per_lane > 0 ? spec.packs_per_lane : 1);
  const int groups = out_packs / packs_per_lane_;

  // Slice (g, c): [point q][pack in group p][input lane j] vec4 over the 4 output channels.
  const VkDeviceSize alignment =
      std::max<VkDeviceSize>({16, info.min_uniform_buffer_offset_alignment, info.min_storage_buffer_offset_alignment});
  const VkDeviceSize slice_bytes = alignUp(VkDeviceSize(kPoints) * packs_per_lane_ * 64, alignment);
  const size_t slice_floats = size_t(slice_bytes / 4);
  std::vector<float> packed(slice_floats * size_t(groups) * size_t(in_packs), 0.f);
  float u[kPoints];
  for (int o = 0; o < out_channels_; ++o) {
    const int g = (o / 4) / packs_per_lane_, p = (o / 4) % packs_per_lane_, r = o % 4;
    for (int i = 0; i < in_channels_; ++i) {
      const bool from_a = i < spec.a_channels;
      const int c = from_a ? i / 4 : a_packs + (i - spec.a_channels) / 4;
      const int j = from_a ? i % 4 : (i - spec.a_channels) % 4;
      winogradTransformKernel(&layer.weight[(size_t(o) * in_channels_ + i) * 27], u);
      const size_t slice = (size_t(g) * in_packs + size_t(c)) * slice_floats;
      for (int q = 0; q < kPoints; ++q) packed[slice + ((size_t(q) * packs_per_lane_ + p) * 4 + j) * 4 + r] = u[q];
    }
  }
  // The uniform block has a fixed declared size, so the last slice needs that much behind it.
  const Buffer& weights = weight_arena.allocate(packed.size() * sizeof(float) + kSliceUniformBytes);
  upload(ctx_, weights, packed.data(), packed.size() * sizeof(float));

  std::vector<float> bias(size_t(out_packs) * 4, 0.f);
  std::copy(layer.bias.begin(), layer.bias.end(), bias.begin());
  bias_ = &weight_arena.allocate(bias.size() * sizeof(float));
  upload(ctx_, *bias_, bias.data(), bias.size() * sizeof(float));
  dummy_ = &weight_arena.allocate(16);

  const uint32_t tiles = uint32_t((spec.depth + 1) / 2) * uint32_t((spec.height + 1) / 2) * uint32_t((spec.width + 1) / 2);
  local_size_ = std::min<uint32_t>(64, (tiles + 7) / 8 * 8);
  groups_x_ = (tiles + local_size_ - 1) / local_size_;
  const uint32_t activation = spec.activation == Epilogue::ReLU ? 1 : spec.activation == Epilogue::Sigmoid ? 2 : 0;
  auto pipelineFor = [&](int packs, bool upsampled) -> const Pipeline& {
    PipelineDesc desc;
    desc.shader = "unet_winograd_slice";
    desc.spec = {local_size_,      uint32_t(spec.depth),  uint32_t(spec.height),    uint32_t(spec.width),
                 uint32_t(packs),  upsampled ? 1u : 0u,   uint32_t(out_packs),      uint32_t(packs_per_lane_),
                 activation,       spec.residual ? 1u : 0u};
    desc.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                     VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                     VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
    desc.push_constant_bytes = 12;
    return ctx_.pipeline(desc);
  };
  const Pipeline& a_pipeline = pipelineFor(a_packs, spec.a_upsampled);
  const Pipeline* b_pipeline = b_packs ? &pipelineFor(b_packs, false) : nullptr;
  for (int c = 0; c < in_packs; ++c) {
    const bool from_b = c >= a_packs;
    for (int g = 0; g < groups; ++g) {
      Part part;
      part.from_b = from_b;
      part.pipeline = from_b ? b_pipeline : &a_pipeline;
      part.push[0] = uint32_t(g);
      part.push[1] = uint32_t(from_b ? c - a_packs : c);
      part.push[2] = (c == 0 ? 1u : 0u) | (c + 1 == in_packs ? 2u : 0u);
      part.weights = BufferRange(weights, (VkDeviceSize(g) * in_packs + c) * slice_bytes, kSliceUniformBytes);
      parts_.push_back(part);
    }
  }
}

PackedShape WinogradConv3dOp::aShape() const { return spec_.aShape(); }
PackedShape WinogradConv3dOp::bShape() const { return spec_.bShape(); }
PackedShape WinogradConv3dOp::outputShape() const { return spec_.outputShape(out_channels_); }

double WinogradConv3dOp::flopPerSample() const {
  return 2.0 * in_channels_ * out_channels_ * 27 * double(outputShape().voxels());
}

void WinogradConv3dOp::record(Recorder& recorder, const Conv3dIo& io, uint32_t batch, const std::string& label) const {
  auto check = [&](const BufferRange& r, const PackedShape& shape, const char* name) {
    if (!r.buffer) throw Error("winograd conv " + label + ": no " + name + " buffer");
    const VkDeviceSize range = r.range == VK_WHOLE_SIZE ? r.buffer->size - r.offset : r.range;
    if (range < shape.bytesPerSample() * batch)
      throw Error("winograd conv " + label + ": " + name + " buffer is smaller than " + std::to_string(batch) +
                  " samples");
  };
  check(io.a, aShape(), "input");
  if (spec_.b_channels) check(io.b, bShape(), "second input");
  if (spec_.residual) check(io.residual, outputShape(), "residual");
  check(io.output, outputShape(), "output");
  const BufferRange residual = spec_.residual ? io.residual : BufferRange(*dummy_);
  for (const Part& part : parts_) {
    recorder.dispatch(*part.pipeline,
                      {{part.from_b ? io.b : io.a, Access::Read},
                       {part.weights, Access::Read},
                       {*bias_, Access::Read},
                       {residual, Access::Read},
                       {io.output, part.push[2] & 1u ? Access::Write : Access::ReadWrite}},
                      part.push, 12, groups_x_, 1, batch, label.c_str());
  }
}

}  // namespace nvd::gpu::ops
