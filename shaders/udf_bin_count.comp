#version 450
// Counting sort of primitives into the uniform cell grid, pass 1: every primitive adds one
// to each cell its bounding box overlaps.
//   kind 0: disks, 2 vec4 each: (centre, radius), (normal, 0); radius 0 bins the centre only.
//   kind 1: triangles, 3 vec4 each: the corners.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int kind = 0;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"

layout(std430, binding = 0) readonly buffer Prims { vec4 prims[]; };
layout(std430, binding = 1) buffer Counts { uint counts[]; };
layout(push_constant) uniform Push { uint primitives; int cells; float cellSize; } pc;

void main() {
  uint i = linearInvocationIndex();
  if (i >= pc.primitives) return;
  vec3 lo, hi;
  if (kind == 0) {
    vec4 c = prims[2 * i];
    lo = c.xyz - vec3(c.w);
    hi = c.xyz + vec3(c.w);
  } else {
    vec3 a = prims[3 * i].xyz, b = prims[3 * i + 1].xyz, c = prims[3 * i + 2].xyz;
    lo = min(a, min(b, c));
    hi = max(a, max(b, c));
  }
  ivec3 c0 = ivec3(cellOfCoordinate(lo.x, pc.cellSize, pc.cells), cellOfCoordinate(lo.y, pc.cellSize, pc.cells),
                   cellOfCoordinate(lo.z, pc.cellSize, pc.cells));
  ivec3 c1 = ivec3(cellOfCoordinate(hi.x, pc.cellSize, pc.cells), cellOfCoordinate(hi.y, pc.cellSize, pc.cells),
                   cellOfCoordinate(hi.z, pc.cellSize, pc.cells));
  for (int x = c0.x; x <= c1.x; ++x)
    for (int y = c0.y; y <= c1.y; ++y)
      for (int z = c0.z; z <= c1.z; ++z) atomicAdd(counts[(x * pc.cells + y) * pc.cells + z], 1u);
}
