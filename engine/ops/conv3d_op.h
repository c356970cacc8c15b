#pragma once
// Host side of shaders/unet_conv3d.comp (ncnn's contract): the constructor builds the
// pipeline with every static size as a specialization constant and uploads the weights
// repacked into the order the shader walks them; record() only binds and dispatches.
//
// Fusions: bias + ReLU/sigmoid epilogue, a residual added after the activation, the input as
// the channel concatenation of two tensors (decoder skip), and input A read at half
// resolution (nearest 2x upsample).
#include <string>
#include <vector>

#include "engine/memory.h"
#include "engine/ops/packed_tensor.h"
#include "net/folded.h"

namespace nvd::gpu {
class Context;
class Pipeline;
class Recorder;
}  // namespace nvd::gpu

namespace nvd::gpu::ops {

enum class Epilogue { None, ReLU, Sigmoid };

// The largest divisor of `value` that is at most `limit` (>= 1): how both conv ops cut their
// output packs into per-lane groups.
int largestDivisorAtMost(int value, int limit);

struct Conv3dSpec {
  int depth = 0, height = 0, width = 0;  // output edges (A's edges are half when upsampled)
  int a_channels = 0;
  bool a_upsampled = false;
  int b_channels = 0;  // 0: no second input
  Epilogue activation = Epilogue::None;
  bool residual = false;  // output += residual (same shape) after the activation
  // Register tile of one lane; 0 picks the default (see conv3d_op.cpp), at most the width.
  int voxels_per_lane = 0;  // along W
  int packs_per_lane = 0;   // output packs (4 channels each)

  // Per-sample tensor shapes every conv op with this spec reads and writes.
  PackedShape aShape() const {
    const int s = a_upsampled ? 2 : 1;
    return {a_channels, depth / s, height / s, width / s};
  }
  PackedShape bShape() const { return {b_channels, depth, height, width}; }
  PackedShape outputShape(int out_channels) const { return {out_channels, depth, height, width}; }
};

// Buffer windows holding `batch` consecutive samples each (b and residual only when used).
struct Conv3dIo {
  BufferRange a, b, residual, output;
};

class Conv3dOp {
 public:
  Conv3dOp(Context& context, Arena& weight_arena, const net::ConvLayer& layer, const Conv3dSpec& spec);

  void record(Recorder& recorder, const Conv3dIo& io, uint32_t batch, const std::string& label) const;

  PackedShape aShape() const;
  PackedShape bShape() const;
  PackedShape outputShape() const;
  double flopPerSample() const;  // 2 per multiply-add, padding zeros not counted
  const Conv3dSpec& spec() const { return spec_; }
  int voxelsPerLane() const { return voxels_per_lane_; }
  int packsPerLane() const { return packs_per_lane_; }

 private:
  Context& ctx_;
  Conv3dSpec spec_;
  int kernel_ = 3, in_channels_ = 0, out_channels_ = 0;
  int voxels_per_lane_ = 8, packs_per_lane_ = 2;
  uint32_t groups_x_ = 1, groups_y_ = 1;
  const Pipeline* pipeline_ = nullptr;
  const Buffer* weights_ = nullptr;
  const Buffer* bias_ = nullptr;
  const Buffer* dummy_ = nullptr;  // bound where an optional input is absent
};

}  // namespace nvd::gpu::ops
