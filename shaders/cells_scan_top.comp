#version 450
// Exclusive scan, pass 2 of 3: one invocation scans the chunk sums in place and appends the
// total. The host keeps the chunk count <= 32768, so a serial loop is cheaper than another
// level of dispatches on a CPU driver and fine on a GPU. (lavapipe silently stops any loop
// after 65535 iterations, the gallivm loop limit, so no shader loop may be longer.)
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Sums { uint sums[]; };
layout(push_constant) uniform Push { uint chunks; } pc;

void main() {
  uint running = 0;
  for (uint c = 0; c < pc.chunks; ++c) {
    uint v = sums[c];
    sums[c] = running;
    running += v;
  }
  sums[pc.chunks] = running;
}
