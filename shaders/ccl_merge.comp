#version 450
// CCL pass 2: every foreground voxel unites with its foreground 26-neighbours that come
// before it in C order (the 13 "previous" offsets), so every adjacent pair is merged once.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Mask { uint mask[]; };
layout(binding = 1, r32ui) coherent uniform uimageBuffer labels;
layout(push_constant) uniform Push { uint voxels; int resolution; } pc;
#include "ccl_union_find.glsl"

void main() {
  uint v = linearInvocationIndex();
  if (v >= pc.voxels || !voxelSet(v)) return;
  int R = pc.resolution;
  ivec3 p = gridCoordinates(v, uint(R));
  for (int dx = -1; dx <= 0; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && (dy > 0 || (dy == 0 && dz >= 0))) continue;  // not before v
        ivec3 q = p + ivec3(dx, dy, dz);
        if (any(lessThan(q, ivec3(0))) || any(greaterThanEqual(q, ivec3(R)))) continue;
        uint u = uint((q.x * R + q.y) * R + q.z);
        if (voxelSet(u)) unite(v, u);
      }
}
