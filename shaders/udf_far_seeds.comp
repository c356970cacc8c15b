#version 450
// The distinct seeds of the 27 cells around each cell, 28 uints per cell (count, then up to
// 27 primitive indices in neighbour order). Far nodes test these instead of re-reading 27
// seeds each: neighbouring cells mostly share a handful of seeds far from the surface.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Seeds { uint seeds[]; };
layout(std430, binding = 1) writeonly buffer FarSeeds { uint farSeeds[]; };
layout(push_constant) uniform Push { int cells; } pc;

void main() {
  uint cell = linearInvocationIndex();
  uint total = uint(pc.cells * pc.cells * pc.cells);
  if (cell >= total) return;
  ivec3 home = gridCoordinates(cell, uint(pc.cells));
  uint found[27];
  uint count = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        ivec3 c = home + ivec3(dx, dy, dz);
        if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(pc.cells)))) continue;
        uint s = seeds[(c.x * pc.cells + c.y) * pc.cells + c.z];
        if (s == 0xffffffffu) continue;
        bool seen = false;
        for (uint m = 0; m < count; ++m) seen = seen || found[m] == s;
        if (!seen) found[count++] = s;
      }
  farSeeds[28 * cell] = count;
  for (uint m = 0; m < count; ++m) farSeeds[28 * cell + 1 + m] = found[m];
}
