#version 450
// CCL pass 4: roots per chunk of voxels (input of the chunk scan).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(binding = 0, r32ui) readonly uniform uimageBuffer labels;  // see ccl_union_find.glsl
layout(std430, binding = 1) writeonly buffer Sums { uint sums[]; };
layout(push_constant) uniform Push { uint voxels; uint chunk; uint chunks; } pc;

void main() {
  uint c = linearInvocationIndex();
  if (c >= pc.chunks) return;
  uint first = c * pc.chunk, last = min(first + pc.chunk, pc.voxels);
  uint n = 0;
  for (uint v = first; v < last; ++v) n += (imageLoad(labels, int(v)).x == v) ? 1u : 0u;
  sums[c] = n;
}
