#version 450
// Counting sort, pass 3 (after the scan of the counts): every primitive writes its index
// into each overlapped cell's slice of `entries`. The order inside a cell depends on atomics;
// every consumer breaks distance ties by primitive index, so results do not.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int kind = 0;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"

layout(std430, binding = 0) readonly buffer Prims { vec4 prims[]; };
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = 2) buffer Cursor { uint cursor[]; };
layout(std430, binding = 3) writeonly buffer Entries { uint entries[]; };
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
      for (int z = c0.z; z <= c1.z; ++z) {
        uint cell = uint((x * pc.cells + y) * pc.cells + z);
        entries[offsets[cell] + atomicAdd(cursor[cell], 1u)] = i;
      }
}
