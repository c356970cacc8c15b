#version 450
// CCL pass 5: roots get consecutive ids in voxel order (chunk offset + rank in the chunk),
// so component k is the one whose smallest voxel index is the k-th smallest.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Labels { uint label[]; };
layout(std430, binding = 1) readonly buffer Sums { uint sums[]; };
layout(std430, binding = 2) writeonly buffer Ids { int ids[]; };
layout(push_constant) uniform Push { uint voxels; uint chunk; uint chunks; } pc;

void main() {
  uint c = linearInvocationIndex();
  if (c >= pc.chunks) return;
  uint first = c * pc.chunk, last = min(first + pc.chunk, pc.voxels);
  uint next = sums[c];
  for (uint v = first; v < last; ++v)
    if (label[v] == v) ids[v] = int(next++);
}
