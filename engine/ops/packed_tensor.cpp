#include "engine/ops/packed_tensor.h"

#include <algorithm>

namespace nvd::gpu::ops {

void packNcdhw(const float* ncdhw, const PackedShape& shape, float* packed) {
  const size_t voxels = shape.voxels();
  std::fill(packed, packed + shape.floatsPerSample(), 0.f);
  for (int c = 0; c < shape.channels; ++c) {
    const float* src = ncdhw + size_t(c) * voxels;
    float* dst = packed + size_t(c / 4) * voxels * 4 + size_t(c % 4);
    for (size_t v = 0; v < voxels; ++v) dst[v * 4] = src[v];
  }
}

void unpackNcdhw(const float* packed, const PackedShape& shape, float* ncdhw) {
  const size_t voxels = shape.voxels();
  for (int c = 0; c < shape.channels; ++c) {
    const float* src = packed + size_t(c / 4) * voxels * 4 + size_t(c % 4);
    float* dst = ncdhw + size_t(c) * voxels;
    for (size_t v = 0; v < voxels; ++v) dst[v] = src[v * 4];
  }
}

}  // namespace nvd::gpu::ops
