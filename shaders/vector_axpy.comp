#version 450
// y[i] = alpha * x[i] + y[i]; the engine's smallest op, used to test buffers, ranges,
// specialization constants and barrier insertion.
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const float alpha = 1.0;

layout(std430, binding = 0) readonly buffer X { float x[]; };
layout(std430, binding = 1) buffer Y { float y[]; };
layout(push_constant) uniform Push { uint count; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < pc.count) y[i] = alpha * x[i] + y[i];
}
