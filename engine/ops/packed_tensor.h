#pragma once
// Channel-packed activations ("pack4"): one sample is [ceil(C/4)][D][H][W] vec4, channel c in
// lane c % 4 of pack c / 4, the padding lanes of the last pack zero. Every UNet shader reads
// and writes this layout; the backend converts NCDHW at the edges.
#include <vulkan/vulkan.h>

#include <cstddef>

namespace nvd::gpu::ops {

struct PackedShape {
  int channels = 0, depth = 0, height = 0, width = 0;

  int packs() const { return (channels + 3) / 4; }
  size_t voxels() const { return size_t(depth) * size_t(height) * size_t(width); }
  size_t floatsPerSample() const { return size_t(packs()) * voxels() * 4; }
  VkDeviceSize bytesPerSample() const { return VkDeviceSize(floatsPerSample()) * sizeof(float); }
};

// One sample: NCDHW floats (C x D x H x W) <-> pack4 floats (floatsPerSample()).
void packNcdhw(const float* ncdhw, const PackedShape& shape, float* packed);
void unpackNcdhw(const float* packed, const PackedShape& shape, float* ncdhw);

}  // namespace nvd::gpu::ops
