#version 450
// CCL pass 3: every foreground voxel points straight at its root (the smallest voxel index
// of its component). Roots never change here, so concurrent compression is safe.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Mask { uint mask[]; };
layout(binding = 1, r32ui) coherent uniform uimageBuffer labels;
layout(push_constant) uniform Push { uint voxels; } pc;
#include "ccl_union_find.glsl"

void main() {
  uint v = linearInvocationIndex();
  if (v >= pc.voxels || labelOf(v) == 0xffffffffu) return;
  imageStore(labels, int(v), uvec4(findRoot(v)));
}
