#version 450
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_ballot : require
// nvd-bench loads: what one per-lane vec4 access costs through each kind of binding
// (bench/bench_loads.cpp). Each lane makes LOADS accesses at consecutive-lane addresses,
// like a conv row read, in a loop that is not unrolled.
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int MODE = 0;   // 0 SSBO vec4, 1 texelFetch, 2 imageLoad, 3 SSBO float, 4 UBO vec4 (dynamic index), 5 SSBO store, 6 imageStore, 7 UBO vec4 (constant index), 8 imageLoad + 8 broadcasts; 9-11: 16 weight vec4 x a lane's vec4 into 4 accumulators, the weights from a UBO at constant offsets (9), imageLoad at constant texels (10), or none (11)
layout(constant_id = 2) const int LOADS = 0;
layout(constant_id = 3) const int ELEMENTS = 1;  // vec4 in the source (power of two)

layout(std430, binding = 0) readonly buffer Storage { vec4 storage_in[]; };
layout(std430, binding = 1) readonly buffer StorageScalar { float storage_scalar[]; };
layout(binding = 2) uniform samplerBuffer texels;
layout(binding = 3, rgba32f) uniform imageBuffer image;
layout(std140, binding = 4) uniform Uniform { vec4 uniform_in[4096]; };
layout(std430, binding = 5) buffer Output { vec4 outputs[]; };

void main() {
  const uint lane = gl_GlobalInvocationID.x;
  vec4 sum = vec4(0.0);
  vec4 acc[4] = vec4[4](vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));
  const vec4 x = vec4(float(lane), float(lane) * 0.5, 1.0, 2.0);
  [[dont_unroll]] for (int k = 0; k < LOADS; ++k) {
    const int i = int((lane + uint(k) * 64u) & uint(ELEMENTS - 1));
    if (MODE == 0) sum += storage_in[i];
    if (MODE == 1) sum += texelFetch(texels, i);
    if (MODE == 2) sum += imageLoad(image, i);
    if (MODE == 3) sum.x += storage_scalar[i];
    if (MODE == 4) sum += uniform_in[i & 4095];
    if (MODE == 5) outputs[i] = vec4(float(k));
    if (MODE == 6) imageStore(image, i, vec4(float(k)));
    if (MODE == 7) sum = sum * uniform_in[7] + uniform_in[9];  // constant offsets
    if (MODE >= 9) {  // a GEMM step with independent accumulators: what loads its weights cost
      [[unroll]] for (int j = 0; j < 16; ++j) {
        const vec4 w = MODE == 9 ? uniform_in[j] : MODE == 10 ? imageLoad(image, j) : x + float(j);
        acc[j % 4] += w * x.x + w.yzwx * x.y;
      }
    }
    if (MODE == 8) {
      const vec4 mine = imageLoad(image, i);
      [[unroll]] for (uint j = 0u; j < 8u; ++j) sum += subgroupBroadcast(mine, j);
    }
  }
  if (MODE < 5 || MODE >= 7) outputs[lane & uint(ELEMENTS - 1)] = sum + acc[0] + acc[1] + acc[2] + acc[3];
}
