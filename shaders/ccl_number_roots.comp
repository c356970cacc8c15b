#version 450
// CCL pass 5: roots get consecutive ids in voxel order (chunk offset + rank in the chunk),
// so component k is the one whose smallest voxel index is the k-th smallest.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(binding = 0, r32ui) readonly uniform uimageBuffer labels;  // see ccl_union_find.glsl
layout(std430, binding = 1) readonly buffer Sums { uint sums[]; };
layout(binding = 2, r32i) writeonly uniform iimageBuffer ids;
layout(push_constant) uniform Push { uint voxels; uint chunk; uint chunks; } pc;

void main() {
  uint c = linearInvocationIndex();
  if (c >= pc.chunks) return;
  uint first = c * pc.chunk, last = min(first + pc.chunk, pc.voxels);
  uint next = sums[c];
  for (uint v = first; v < last; ++v)
    if (imageLoad(labels, int(v)).x == v) imageStore(ids, int(v), ivec4(next++));
}
