#pragma once
// Host side of the Winograd F(4x4x4, 3x3x3) convolution (stride 1, zero padding 1) in three
// dispatches (ncnn's contract: pipelines and transformed weights in the constructor, record()
// only binds and dispatches):
//   shaders/unet_winograd_input.comp   B^T d B per 6x6x6 input block -> transformed
//   shaders/unet_winograd_gemm.comp    per point: U (host-transformed weights) x transformed -> products
//   shaders/unet_winograd_output.comp  A^T m A per tile, bias, activation, residual -> output
// 216 products per 64 outputs and input channel instead of 64 x 27 (8x fewer multiply-adds),
// paid for with the transforms, two scratch tensors (transformed, products) that the caller
// provides, sized by transformedBytes()/productBytes() for a batch, and weights 8x the
// kernel's size (216 transformed values per 27 taps).
//
// Same Conv3dSpec and Conv3dIo as Conv3dOp (fused bias + activation, residual after the
// activation, the input as the concatenation A ++ B), except that A cannot be read
// upsampled: that case stays on Conv3dOp's folded-upsample path.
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

// The scratch tensors of one record(); one pair can serve every Winograd op of a network.
struct WinogradScratch {
  BufferRange transformed, products;
};

class WinogradConv3dOp {
 public:
  // spec.packs_per_lane: output packs per GEMM lane (0: the default, 4, or the largest divisor
  // of the output packs below it); tiles_per_lane: tiles per GEMM lane (0: the default, 32 or
  // 4 samples' tiles if fewer);
  // wide_stores: store vec4 as 64-bit pairs where the device has shaderInt64
  // (shaders/unet_vec4_store.glsl; false: always vec4, e.g. to test that path).
  WinogradConv3dOp(Context& context, Arena& weight_arena, const net::ConvLayer& layer, const Conv3dSpec& spec,
                   int tiles_per_lane = 0, bool wide_stores = true);

  // Whether a conv can take this path: kernel 3 and an input not read upsampled.
  static bool supports(const net::ConvLayer& layer, const Conv3dSpec& spec) {
    return layer.kernel == 3 && !spec.a_upsampled;
  }

  VkDeviceSize transformedBytes(uint32_t batch) const;
  VkDeviceSize productBytes(uint32_t batch) const;
  void record(Recorder& recorder, const Conv3dIo& io, const WinogradScratch& scratch, uint32_t batch,
              const std::string& label) const;

  PackedShape aShape() const;
  PackedShape bShape() const;
  PackedShape outputShape() const;
  double flopPerSample() const;  // of the direct convolution, so GFLOP/s compare across paths
  const Conv3dSpec& spec() const { return spec_; }
  int packsPerLane() const { return packs_per_lane_; }
  int tilesPerLane() const { return tiles_per_lane_; }
  bool wideStores() const { return wide_stores_; }

 private:
  uint32_t paddedTiles(uint32_t batch) const;
  uint32_t productPitch(uint32_t batch) const;

  Context& ctx_;
  Conv3dSpec spec_;
  int in_channels_ = 0, out_channels_ = 0;
  int a_packs_ = 0, b_packs_ = 0, out_packs_ = 0;
  int packs_per_lane_ = 4, tiles_per_lane_ = 32;
  uint32_t tiles_per_sample_ = 0;
  uint32_t transform_local_size_ = 64;
  bool wide_stores_ = false;
  const Pipeline* input_ = nullptr;
  const Pipeline* gemm_ = nullptr;
  const Pipeline* output_ = nullptr;
  const Buffer* weights_ = nullptr;
  const Buffer* bias_ = nullptr;
  const Buffer* dummy_ = nullptr;  // bound where the residual is absent
};

// G g G^T along each axis of one 3x3x3 kernel g[kd][kh][kw] -> u[a][b][c] (6x6x6), with G
// the F(4, 3) kernel transform of unet_winograd_input.comp's points (rows scaled to match
// its integer B^T).
void winogradTransformKernel(const float* g, float* u);

}  // namespace nvd::gpu::ops
