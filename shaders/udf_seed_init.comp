#version 450
// Seeds for the jump flood: every cell starts with the primitive of its own entry list whose
// reference point is closest to the cell centre (none: 0xffffffff).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int kind = 0;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"

layout(std430, binding = 0) readonly buffer Prims { vec4 prims[]; };
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = 2) readonly buffer Entries { uint entries[]; };
layout(std430, binding = 3) writeonly buffer Seeds { uint seeds[]; };
layout(push_constant) uniform Push { int cells; float cellSize; } pc;
#include "udf_primitive.glsl"

void main() {
  uint cell = linearInvocationIndex();
  uint total = uint(pc.cells * pc.cells * pc.cells);
  if (cell >= total) return;
  ivec3 c = gridCoordinates(cell, uint(pc.cells));
  vec3 x = cellCentre(c, pc.cellSize);
  float bestD2 = 1e30;
  uint bestI = 0xffffffffu;
  vec3 bestQ = vec3(0.0);
  uint e1 = offsets[cell + 1];
  for (uint e = offsets[cell]; e < e1; ++e) {
    uint i = entries[e];
    vec3 q = referencePoint(i, x);
    vec3 v = q - x;
    keepCloser(bestD2, bestI, bestQ, dot(v, v), i, q);
  }
  seeds[cell] = bestI;
}
