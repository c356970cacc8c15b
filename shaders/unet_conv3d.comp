#version 450
#extension GL_EXT_control_flow_attributes : require
// Direct 3D convolution (kernel 1 or 3, stride 1, zero padding K/2) on channel-packed
// activations: a tensor is [batch][channels/4][D][H][W] vec4 ("pack4"), padded channels zero.
//   out[o][p] = act(bias[o] + sum_{i,t} W[o][i][t] * in[i][p + t - K/2]) + residual[o][p]
// The input is the channel concatenation of A (A_PACKS packs) and B (B_PACKS packs), so a
// decoder conv reads the skip tensor in place; A may be stored at half resolution (nearest
// 2x upsample fused into the conv, see FOLDED_UPSAMPLE).
//
// Register tile: a lane computes V consecutive voxels along W for P output packs (V*P vec4
// accumulators). Per input pack and row (kd, kh) it loads the V+K-1 input vec4 of its row
// and the row's K*P*4 weight vec4 once; each input is reused for K taps and P packs, each
// weight for V voxels.
//
// Why texel buffers (measured on llvmpipe 22.3, `nvd-bench loads`, and in its JIT code):
// there every buffer read is a per-lane gather, uniform-buffer reads with constant offsets
// included (no broadcast path), and a storage-buffer read is the slowest (a branchy loop
// over lanes and components); an imageLoad of a vec4 texel is 8 vector loads and a
// transpose, ~3x cheaper. subgroupBroadcast is a loop over lanes there, so the weights are
// simply read by every lane at the same address (on GPUs a cached broadcast read). The
// loops over packs and rows stay loops: the code of one row iteration is what the CPU's
// instruction cache sees.
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int D = 1;
layout(constant_id = 2) const int H = 1;
layout(constant_id = 3) const int W = 1;
layout(constant_id = 4) const int K = 3;
layout(constant_id = 5) const int A_PACKS = 1;
layout(constant_id = 6) const int B_PACKS = 0;
layout(constant_id = 7) const int A_UPSAMPLED = 0;
layout(constant_id = 8) const int OUT_PACKS = 1;
layout(constant_id = 9) const int P = 1;            // output packs per lane
layout(constant_id = 10) const int V = 1;           // voxels per lane along W
layout(constant_id = 11) const int ACTIVATION = 0;  // 0 none, 1 ReLU, 2 sigmoid
layout(constant_id = 12) const int RESIDUAL = 0;

const int PAD = K / 2;
const int ROW = V + K - 1;
const int TILES_W = (W + V - 1) / V;
const int AD = A_UPSAMPLED != 0 ? D / 2 : D;
const int AH = A_UPSAMPLED != 0 ? H / 2 : H;
const int AW = A_UPSAMPLED != 0 ? W / 2 : W;
// Weights of one (input pack, kd, kh) row for one output group: [kw][pack p][input lane j]
// vec4 over the pack's 4 output channels.
const int ROW_WEIGHTS = K * P * 4;
// A 3x3x3 conv of a nearest-2x-upsampled input is, per output parity, a 2x2x2 conv of the
// coarse input with taps summed on the host: along an axis an even output 2Z reads coarse
// Z-1 (tap 0) and Z (taps 1+2), an odd 2Z+1 reads Z (taps 0+1) and Z+1 (tap 2). Same
// function, 8 products instead of 27. A's weights are then [parity (pz, py)][pack][dz][dy]
// rows of 4 terms (even-left, even-right, odd-left, odd-right along W) x P x 4 vec4.
const int FOLDED_UPSAMPLE = K == 3 ? (A_UPSAMPLED != 0 ? 1 - V % 2 : 0) : 0;
const int FOLDED_ROW_WEIGHTS = 4 * P * 4;
const int COARSE_ROW = V / 2 + 2;
const int A_WEIGHTS = FOLDED_UPSAMPLE != 0 ? 4 * A_PACKS * 4 * FOLDED_ROW_WEIGHTS : A_PACKS * K * K * ROW_WEIGHTS;
const int GROUP_STRIDE = A_WEIGHTS + B_PACKS * K * K * ROW_WEIGHTS;  // vec4 per output group

layout(binding = 0, rgba32f) uniform readonly imageBuffer a_in;
layout(binding = 1, rgba32f) uniform readonly imageBuffer b_in;
layout(binding = 2, rgba32f) uniform readonly imageBuffer weights;
layout(std430, binding = 3) readonly buffer Bias { vec4 bias[]; };
layout(std430, binding = 4) readonly buffer Residual { vec4 residual[]; };
layout(std430, binding = 5) writeonly buffer Output { vec4 outputs[]; };

vec4 acc[V * P];
vec4 row[ROW];

// acc[v][p] += sum_kw Wt[kw][p] * row[v + kw], Wt a mat4 given as 4 columns (column j: the
// pack's 4 output channels' weights for input channel j).
void accumulateRow(int weight_row) {
  vec4 wt[ROW_WEIGHTS];
  [[unroll]] for (int e = 0; e < ROW_WEIGHTS; ++e) wt[e] = imageLoad(weights, weight_row + e);
  // Voxel-major order: each accumulator is read and written once per row (they live in
  // memory on a CPU), the weights are reused from registers or as memory operands.
  [[unroll]] for (int v = 0; v < V; ++v) {
    [[unroll]] for (int p = 0; p < P; ++p) {
      // Sums as balanced trees: llvmpipe has no FMA and keeps the order as written, so a
      // running sum would be one long chain of dependent adds per accumulator.
      vec4 tap[K];
      [[unroll]] for (int kw = 0; kw < K; ++kw) {
        const int e = (kw * P + p) * 4;
        const vec4 x = row[v + kw];
        tap[kw] = (wt[e] * x.x + wt[e + 1] * x.y) + (wt[e + 2] * x.z + wt[e + 3] * x.w);
      }
      acc[v * P + p] += K == 3 ? (tap[0] + tap[1]) + tap[min(2, K - 1)] : tap[0];
    }
  }
}

vec4 coarse_row[COARSE_ROW];

// The folded-upsample counterpart of accumulateRow: coarse_row[i] is coarse W position
// w0/2 - 1 + i; output voxel 2t reads coarse_row[t], [t+1], voxel 2t+1 reads [t+1], [t+2].
void accumulateCoarseRow(int weight_row) {
  vec4 wt[FOLDED_ROW_WEIGHTS];
  [[unroll]] for (int e = 0; e < FOLDED_ROW_WEIGHTS; ++e) wt[e] = imageLoad(weights, weight_row + e);
  [[unroll]] for (int v = 0; v < V; ++v) {
    const int t = v / 2, odd = v % 2;
    [[unroll]] for (int p = 0; p < P; ++p) {
      const int e0 = ((2 * odd) * P + p) * 4, e1 = ((2 * odd + 1) * P + p) * 4;
      const vec4 x0 = coarse_row[t + odd], x1 = coarse_row[t + odd + 1];
      const vec4 left = (wt[e0] * x0.x + wt[e0 + 1] * x0.y) + (wt[e0 + 2] * x0.z + wt[e0 + 3] * x0.w);
      const vec4 right = (wt[e1] * x1.x + wt[e1 + 1] * x1.y) + (wt[e1 + 2] * x1.z + wt[e1 + 3] * x1.w);
      acc[v * P + p] += left + right;
    }
  }
}

void main() {
  const uint lane = gl_GlobalInvocationID.x;
  const bool in_output = lane < uint(D * H * TILES_W);
  const uint tile = in_output ? lane : 0u;
  const int w0 = int(tile % uint(TILES_W)) * V;
  const int h = int((tile / uint(TILES_W)) % uint(H));
  const int d = int(tile / uint(TILES_W * H));
  const uint group = gl_WorkGroupID.y;  // output-pack group
  const uint n = gl_WorkGroupID.z;      // sample within the batch
  const int group_weights = int(group) * GROUP_STRIDE;

  [[unroll]] for (int i = 0; i < V * P; ++i) acc[i] = vec4(0.0);

  if (FOLDED_UPSAMPLE != 0) {
    // w0 is even; this lane's output parities along D and H pick its weight set.
    const int parity = (d & 1) * 2 + (h & 1);
    for (int c = 0; c < A_PACKS; ++c) {
      const int plane = (int(n) * A_PACKS + c) * AD;
      for (int dz = 0; dz < 2; ++dz) {
        const int cd = (d >> 1) + dz - 1 + (d & 1);
        const bool d_in = cd >= 0 && cd < AD;
        for (int dy = 0; dy < 2; ++dy) {
          const int ch = (h >> 1) + dy - 1 + (h & 1);
          const bool dh_in = d_in && ch >= 0 && ch < AH;
          const int line = ((plane + cd) * AH + ch) * AW;
          [[unroll]] for (int i = 0; i < COARSE_ROW; ++i) {
            const int cw = w0 / 2 - 1 + i;
            const bool inside = dh_in && cw >= 0 && cw < AW;
            const vec4 t = imageLoad(a_in, inside ? line + cw : 0);
            coarse_row[i] = inside ? t : vec4(0.0);
          }
          accumulateCoarseRow(group_weights + (((parity * A_PACKS + c) * 2 + dz) * 2 + dy) * FOLDED_ROW_WEIGHTS);
        }
      }
    }
  }
  for (int c = 0; c < (FOLDED_UPSAMPLE != 0 ? 0 : A_PACKS); ++c) {
    const int plane = (int(n) * A_PACKS + c) * AD;
    for (int kd = 0; kd < K; ++kd) {
      const int sd = d + kd - PAD;
      const bool d_in = sd >= 0 && sd < D;
      const int ad = A_UPSAMPLED != 0 ? (sd >> 1) : sd;
      for (int kh = 0; kh < K; ++kh) {
        const int sh = h + kh - PAD;
        const bool dh_in = d_in && sh >= 0 && sh < H;
        const int ah = A_UPSAMPLED != 0 ? (sh >> 1) : sh;
        const int line = ((plane + ad) * AH + ah) * AW;
        [[unroll]] for (int i = 0; i < ROW; ++i) {
          const int sw = w0 - PAD + i;
          const int aw = A_UPSAMPLED != 0 ? (sw >> 1) : sw;
          const bool inside = dh_in && sw >= 0 && sw < W;
          const vec4 t = imageLoad(a_in, inside ? line + aw : 0);
          row[i] = inside ? t : vec4(0.0);
        }
        accumulateRow(group_weights + ((c * K + kd) * K + kh) * ROW_WEIGHTS);
      }
    }
  }
  for (int c = 0; c < B_PACKS; ++c) {
    const int plane = (int(n) * B_PACKS + c) * D;
    for (int kd = 0; kd < K; ++kd) {
      const int sd = d + kd - PAD;
      const bool d_in = sd >= 0 && sd < D;
      for (int kh = 0; kh < K; ++kh) {
        const int sh = h + kh - PAD;
        const bool dh_in = d_in && sh >= 0 && sh < H;
        const int line = ((plane + sd) * H + sh) * W;
        [[unroll]] for (int i = 0; i < ROW; ++i) {
          const int sw = w0 - PAD + i;
          const bool inside = dh_in && sw >= 0 && sw < W;
          const vec4 t = imageLoad(b_in, inside ? line + sw : 0);
          row[i] = inside ? t : vec4(0.0);
        }
        accumulateRow(group_weights + A_WEIGHTS + ((c * K + kd) * K + kh) * ROW_WEIGHTS);
      }
    }
  }

  if (!in_output) return;
  [[unroll]] for (int p = 0; p < P; ++p) {
    const uint pack = group * uint(P) + uint(p);
    const vec4 b = bias[pack];
    const uint line = (((n * uint(OUT_PACKS) + pack) * uint(D) + uint(d)) * uint(H) + uint(h)) * uint(W);
    [[unroll]] for (int v = 0; v < V; ++v) {
      if (w0 + v < W) {
        vec4 y = acc[v * P + p] + b;
        if (ACTIVATION == 1) y = max(y, vec4(0.0));
        if (ACTIVATION == 2) y = vec4(1.0) / (vec4(1.0) + exp(-y));
        const uint o = line + uint(w0 + v);
        if (RESIDUAL != 0) y += residual[o];
        outputs[o] = y;
      }
    }
  }
}
