#version 450
// One jump-flood pass over the cell grid (Rong & Tan 2006): each cell keeps the best of its
// own seed and the seeds of the 26 cells `step` away, measured from its centre. Passes with
// steps N/2, ..., 1 and a final 1 give near-exact nearest primitives per cell centre; those
// are only used as upper bounds and far-field estimates, never as the exact answer.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int kind = 0;
#include "cells_dispatch.glsl"
#include "udf_geometry.glsl"

layout(std430, binding = 0) readonly buffer Prims { vec4 prims[]; };
layout(std430, binding = 1) readonly buffer SeedsIn { uint seedsIn[]; };
layout(std430, binding = 2) writeonly buffer SeedsOut { uint seedsOut[]; };
layout(push_constant) uniform Push { int cells; float cellSize; int step; } pc;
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
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        ivec3 n = c + pc.step * ivec3(dx, dy, dz);
        if (any(lessThan(n, ivec3(0))) || any(greaterThanEqual(n, ivec3(pc.cells)))) continue;
        uint s = seedsIn[(n.x * pc.cells + n.y) * pc.cells + n.z];
        if (s == 0xffffffffu) continue;
        vec3 q = referencePoint(s, x);
        vec3 v = q - x;
        keepCloser(bestD2, bestI, bestQ, dot(v, v), s, q);
      }
  seedsOut[cell] = bestI;
}
