#version 450
// CCL pass 6: every voxel takes its root's id; background -1. Roots already hold their id
// from the previous pass and are only re-read, so no voxel is both read and rewritten here.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Labels { uint label[]; };
layout(std430, binding = 1) buffer Ids { int ids[]; };
layout(push_constant) uniform Push { uint voxels; } pc;

void main() {
  uint v = linearInvocationIndex();
  if (v >= pc.voxels) return;
  uint root = label[v];
  if (root == 0xffffffffu) ids[v] = -1;
  else if (root != v) ids[v] = ids[root];
}
