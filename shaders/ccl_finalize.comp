#version 450
// CCL pass 6: every voxel takes its root's id; background -1. Roots already hold their id
// from the previous pass and are only re-read, so no voxel is both read and rewritten here.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(binding = 0, r32ui) readonly uniform uimageBuffer labels;  // see ccl_union_find.glsl
layout(binding = 1, r32i) uniform iimageBuffer ids;
layout(push_constant) uniform Push { uint voxels; } pc;

void main() {
  uint v = linearInvocationIndex();
  if (v >= pc.voxels) return;
  uint root = imageLoad(labels, int(v)).x;
  if (root == 0xffffffffu) imageStore(ids, int(v), ivec4(-1));
  else if (root != v) imageStore(ids, int(v), imageLoad(ids, int(root)));
}
