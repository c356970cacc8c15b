#version 450
// out[i] = texel i of an rgba32f storage texel buffer: tests the engine's texel-buffer views
// (offset, range, the vec4 format) against a plain storage-buffer write.
layout(local_size_x_id = 0) in;

layout(binding = 0, rgba32f) uniform readonly imageBuffer texels;
layout(std430, binding = 1) writeonly buffer Output { vec4 outputs[]; };
layout(push_constant) uniform Push { uint count; } pc;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i < pc.count) outputs[i] = imageLoad(texels, int(i));
}
