#pragma once
// Host side of shaders/unet_winograd_slice.comp: a 3x3x3 stride-1 pad-1 convolution as
// Winograd F(2x2x2, 3x3x3). Same contract as Conv3dOp (Conv3dSpec, Conv3dIo, the fused
// epilogue, the concatenated second input and the upsampled first input); the weights are
// transformed on the host (G g G^T along each axis) and packed per (output group, input
// pack) at uniform-binding-offset alignment, one dispatch each.
#include <string>
#include <vector>

#include "engine/memory.h"
#include "engine/ops/conv3d_op.h"
#include "engine/ops/packed_tensor.h"
#include "net/folded.h"

namespace nvd::gpu {
class Context;
class Pipeline;
class Recorder;
}  // namespace nvd::gpu

namespace nvd::gpu::ops {

class WinogradConv3dOp {
 public:
  // spec.packs_per_lane: output packs per lane, 1..4 (0: 1; otherwise the largest divisor
  // of the output packs up to it); the voxel tile is always one 2x2x2 Winograd tile.
  WinogradConv3dOp(Context& context, Arena& weight_arena, const net::ConvLayer& layer, const Conv3dSpec& spec);

  // Whether a layer can take this path: kernel 3 (stride 1 and padding 1 are the U-Net's).
  static bool supports(const net::ConvLayer& layer) { return layer.kernel == 3; }

  void record(Recorder& recorder, const Conv3dIo& io, uint32_t batch, const std::string& label) const;

  PackedShape aShape() const;
  PackedShape bShape() const;
  PackedShape outputShape() const;
  double flopPerSample() const;  // of the direct convolution, so GFLOP/s compare across paths
  const Conv3dSpec& spec() const { return spec_; }
  int packsPerLane() const { return packs_per_lane_; }

 private:
  struct Part {  // one dispatch: one (output group, input pack)
    const Pipeline* pipeline = nullptr;
    bool from_b = false;
    uint32_t push[3] = {0, 0, 0};  // group, pack within the bound tensor, FIRST|LAST
    BufferRange weights;
  };
  Context& ctx_;
  Conv3dSpec spec_;
  int in_channels_ = 0, out_channels_ = 0;
  int packs_per_lane_ = 4;
  uint32_t local_size_ = 64, groups_x_ = 1;
  const Buffer* bias_ = nullptr;
  const Buffer* dummy_ = nullptr;
  std::vector<Part> parts_;
};

// G g G^T along each axis of one 3x3x3 kernel g[kd][kh][kw] -> u[a][b][c] (4x4x4), with
// G = [1 0 0; 1/2 1/2 1/2; 1/2 -1/2 1/2; 0 0 1].
void winogradTransformKernel(const float* g, float* u);

}  // namespace nvd::gpu::ops
