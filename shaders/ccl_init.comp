#version 450
// CCL pass 1: every foreground voxel is its own set; background gets 0xffffffff.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Mask { uint mask[]; };  // uint8 per voxel, packed
layout(binding = 1, r32ui) writeonly uniform uimageBuffer labels;  // see ccl_union_find.glsl
layout(push_constant) uniform Push { uint voxels; } pc;

void main() {
  uint v = linearInvocationIndex();
  if (v >= pc.voxels) return;
  bool set = ((mask[v >> 2] >> ((v & 3u) * 8u)) & 0xffu) != 0u;
  imageStore(labels, int(v), uvec4(set ? v : 0xffffffffu));
}
