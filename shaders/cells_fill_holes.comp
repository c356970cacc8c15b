#version 450
// Hole filling along the direction field (reference notes 5.2, cleaned up). From every band
// voxel v, march one voxel at a time along +g(v) and -g(v), snapping to the nearest voxel.
// A direction stops at the grid edge, at d > band, at a jump |d - d_prev| > maxChange, or
// where g stops being parallel to g(v) (cos < directionCos); once per direction, a voxel
// with cos < crossingCos and d < one voxel is taken as the surface crossing and the test
// flips sign from there on. If strictly more than half of v and the visited voxels are
// boundary, all of them become boundary. Flags are read from maskIn and OR-ed into maskOut
// (a copy of maskIn), so the result does not depend on the order voxels run in.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int maxSteps = 32;
#include "cells_dispatch.glsl"
#include "cells_octahedral.glsl"

// Texel buffers, so grids beyond maxStorageBufferRange bind (the limit counts texels).
layout(binding = 0, r32f) readonly uniform imageBuffer dist;
layout(binding = 1, r32ui) readonly uniform uimageBuffer dir;
layout(std430, binding = 2) readonly buffer MaskIn { uint maskIn[]; };
layout(std430, binding = 3) buffer MaskOut { uint maskOut[]; };
layout(push_constant) uniform Push {
  uint voxels;
  int resolution;
  float band;
  float voxel;
  float directionCos;
  float crossingCos;
  float maxChange;
} pc;

uint flagOf(uint v) { return (maskIn[v >> 2] >> ((v & 3u) * 8u)) & 0xffu; }

void main() {
  uint v = linearInvocationIndex();
  if (v >= pc.voxels) return;
  float dv = imageLoad(dist, int(v)).x;
  if (!(dv <= pc.band)) return;
  int R = pc.resolution;
  ivec3 p = gridCoordinates(v, uint(R));
  vec3 n = decodeOctahedral(imageLoad(dir, int(v)).x);
  uint visited[2 * maxSteps];
  int count = 0;
  uint votes = flagOf(v) != 0u ? 1u : 0u;
  for (int s = -1; s <= 1; s += 2) {
    float sign = 1.0;
    bool crossed = false;
    float prev = dv;
    ivec3 last = p;
    for (int t = 1; t <= maxSteps; ++t) {
      precise vec3 pos = vec3(p) + (float(t) * float(s)) * n;
      ivec3 u = ivec3(floor(pos + 0.5));
      if (any(lessThan(u, ivec3(0))) || any(greaterThanEqual(u, ivec3(R)))) break;
      if (u == last) continue;
      last = u;
      uint ui = uint((u.x * R + u.y) * R + u.z);
      float du = imageLoad(dist, int(ui)).x;
      if (!(du <= pc.band) || abs(du - prev) > pc.maxChange) break;
      float c = dot(n, decodeOctahedral(imageLoad(dir, int(ui)).x));
      if (sign * c < pc.directionCos) {
        if (crossed || !(c < pc.crossingCos && du < pc.voxel)) break;
        crossed = true;
        sign = -1.0;
      }
      prev = du;
      visited[count++] = ui;
      if (flagOf(ui) != 0u) ++votes;
    }
  }
  if (2u * votes <= uint(count + 1)) return;
  atomicOr(maskOut[v >> 2], 1u << ((v & 3u) * 8u));
  for (int m = 0; m < count; ++m) atomicOr(maskOut[visited[m] >> 2], 1u << ((visited[m] & 3u) * 8u));
}
