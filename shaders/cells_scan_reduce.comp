#version 450
// Exclusive scan, pass 1 of 3: every invocation sums one chunk of the input.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Values { uint values[]; };
layout(std430, binding = 1) writeonly buffer Sums { uint sums[]; };
layout(push_constant) uniform Push { uint count; uint chunk; uint chunks; } pc;

void main() {
  uint c = linearInvocationIndex();
  if (c >= pc.chunks) return;
  uint first = c * pc.chunk;
  uint last = min(first + pc.chunk, pc.count);
  uint s = 0;
  for (uint i = first; i < last; ++i) s += values[i];
  sums[c] = s;
}
