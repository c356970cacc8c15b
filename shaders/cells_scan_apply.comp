#version 450
// Exclusive scan, pass 3 of 3: every invocation re-walks its chunk from the chunk's offset.
// out has count + 1 entries; the last one receives the total.
#extension GL_GOOGLE_include_directive : require
layout(local_size_x_id = 0) in;
#include "cells_dispatch.glsl"

layout(std430, binding = 0) readonly buffer Values { uint values[]; };
layout(std430, binding = 1) readonly buffer Sums { uint sums[]; };
layout(std430, binding = 2) writeonly buffer Out { uint prefix[]; };
layout(push_constant) uniform Push { uint count; uint chunk; uint chunks; } pc;

void main() {
  uint c = linearInvocationIndex();
  if (c >= pc.chunks) return;
  uint first = c * pc.chunk;
  uint last = min(first + pc.chunk, pc.count);
  uint running = sums[c];
  for (uint i = first; i < last; ++i) {
    prefix[i] = running;
    running += values[i];
  }
  if (c == pc.chunks - 1) prefix[pc.count] = sums[pc.chunks];
}
