// Winograd F(4x4x4, 3x3x3), stage 2 of 3: per transform-domain point q a matrix product over
// the input channels,  products[q][o][tile] = sum_i U[q][o][i] * transformed[q][i][tile],
// U the host-transformed weights (G g G^T along each axis).
//
// Register tile: a lane computes MR consecutive tiles x NR output packs of one point. Per
// input pack it loads MR transformed vec4 and 4*NR weight vec4 (a mat4 per output pack:
// column j holds the pack's 4 output channels' weights for input channel j), so each load
// feeds 4*NR or MR*4 multiply-adds. The lanes of a subgroup share a point (so a weight read
// is one address) and take consecutive tile blocks; the point is part of the lane index,
// not the workgroup, so small layers still fill whole subgroups.
//
// Included by unet_winograd_gemm.comp and unet_winograd_gemm_wide.comp (unet_vec4_store.glsl).
// The channel counts come in push constants so layers share pipelines (see
// unet_winograd_input.glsl); only the register tile is compiled in.
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int MR = 1;  // tiles per lane
layout(constant_id = 2) const int NR = 1;  // output packs per lane, divides the output packs

layout(binding = 0, rgba32f) uniform readonly imageBuffer transformed;  // see unet_winograd_input.glsl
layout(binding = 1, rgba32f) uniform readonly imageBuffer weights;      // [q][in pack][group][p][j]
layout(std430, binding = 2) writeonly buffer Products { Vec4Store products[]; };  // [q][out pack][tile]
layout(push_constant) uniform Push {
  uint product_pitch;  // texels per (point, pack) row of products
  uint blocks;         // lane blocks of MR tiles
  uint tiles;          // real tiles; the padding lanes re-read the last one
  int IN_PACKS, OUT_PACKS;
} pc;

vec4 acc[MR * NR];

void main() {
  const int IN_PACKS = pc.IN_PACKS, OUT_PACKS = pc.OUT_PACKS, GROUPS = OUT_PACKS / NR;
  const uint lane = gl_GlobalInvocationID.x;
  if (lane >= pc.blocks * 216u) return;
  const uint block = lane % pc.blocks, q = lane / pc.blocks, group = gl_WorkGroupID.y;
  const int first_tile = int(block) * MR;
  // Texel of (tile, pack 0, q) in transformed's [block][pack][q / 4][tile in block][q % 4].
  int texel[MR];
  [[unroll]] for (int i = 0; i < MR; ++i) {
    const int t = min(first_tile + i, int(pc.tiles) - 1);
    texel[i] = ((t / MR * IN_PACKS * 54 + int(q) / 4) * MR + t % MR) * 4 + int(q) % 4;
  }
  [[unroll]] for (int e = 0; e < MR * NR; ++e) acc[e] = vec4(0.0);
  for (int c = 0; c < IN_PACKS; ++c) {
    const int weight_row = ((int(q) * IN_PACKS + c) * GROUPS + int(group)) * NR * 4;
    vec4 wt[NR * 4];
    [[unroll]] for (int e = 0; e < NR * 4; ++e) wt[e] = imageLoad(weights, weight_row + e);
    [[unroll]] for (int i = 0; i < MR; ++i) {
      const vec4 v = imageLoad(transformed, texel[i] + c * 216 * MR);
      [[unroll]] for (int p = 0; p < NR; ++p)
        acc[i * NR + p] += (wt[p * 4] * v.x + wt[p * 4 + 1] * v.y) + (wt[p * 4 + 2] * v.z + wt[p * 4 + 3] * v.w);
    }
  }
  [[unroll]] for (int p = 0; p < NR; ++p) {
    const uint out_row = (q * uint(OUT_PACKS) + group * uint(NR) + uint(p)) * pc.product_pitch + uint(first_tile);
    [[unroll]] for (int i = 0; i < MR; ++i) products[out_row + uint(i)] = toStored(acc[i * NR + p]);
  }
}
