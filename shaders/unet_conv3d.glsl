// Direct 3D convolution (kernel 1 or 3, stride 1, zero padding kernel/2) on channel-packed
// activations: a tensor is [batch][channels/4][D][H][W] vec4 ("pack4"), padded channels zero.
//   out[o][p] = act(bias[o] + sum_{i,t} W[o][i][t] * in[i][p + t - K/2]) + residual[o][p]
// The input is the channel concatenation of A (A_PACKS packs) and B (B_PACKS packs), so a
// decoder conv reads the skip tensor in place; A may be stored at half resolution and read at
// index >> 1, which fuses the nearest 2x upsample into the conv.
//
// Register blocking (lavapipe pays ~1 ns per per-lane load and ~0.03 ns per FMA): one lane
// computes V consecutive voxels along W for P output packs (V*P vec4 accumulators). For each
// input pack and (kd, kh) it loads the V+K-1 input vec4 of its row once and reuses each for
// up to K taps and P packs; the P*16 weights of a tap are the same for the whole workgroup
// (output-channel group = workgroup y), so their loads are dynamically uniform.
// The loops that index the register arrays (kw, voxels, packs) are fully unrolled:
// dynamically indexed arrays are slow there. The weight offsets depend on the input pack and
// the tap, so llvmpipe gathers them per lane; unet_conv3d_slice.comp avoids that where the
// spatial size leaves enough workgroups per dispatch.
//
// The includer defines WEIGHTS_IN_UNIFORM_BUFFER (weights of the bound output groups fit in
// 64 KiB, the uniform-buffer limit) or not (storage buffer).
#extension GL_EXT_control_flow_attributes : require

// The (kd, kh) loops stay loops unless TAP_LOOP_ATTRIBUTE says otherwise: unrolling them
// multiplies the JIT time of every pipeline without touching the register-array indexing.
#ifndef TAP_LOOP_ATTRIBUTE
#define TAP_LOOP_ATTRIBUTE [[dont_unroll]]
#endif

layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int D = 1;
layout(constant_id = 2) const int H = 1;
layout(constant_id = 3) const int W = 1;
layout(constant_id = 4) const int K = 3;
layout(constant_id = 5) const int A_PACKS = 1;
layout(constant_id = 6) const int B_PACKS = 0;
layout(constant_id = 7) const int A_UPSAMPLED = 0;
layout(constant_id = 8) const int OUT_PACKS = 1;
layout(constant_id = 9) const int P = 1;          // output packs per lane
layout(constant_id = 10) const int V = 1;         // voxels per lane along W
layout(constant_id = 11) const int ACTIVATION = 0;  // 0 none, 1 ReLU, 2 sigmoid
layout(constant_id = 12) const int RESIDUAL = 0;
layout(constant_id = 13) const int GROUP_STRIDE = 1;  // vec4 between output groups' weights

const int PAD = K / 2;
const int TAPS = K * K * K;
const int ROW = V + K - 1;
const int TILES_W = (W + V - 1) / V;
const int AD = A_UPSAMPLED != 0 ? D / 2 : D;
const int AH = A_UPSAMPLED != 0 ? H / 2 : H;
const int AW = A_UPSAMPLED != 0 ? W / 2 : W;

layout(std430, binding = 0) readonly buffer InputA { vec4 a_in[]; };
layout(std430, binding = 1) readonly buffer InputB { vec4 b_in[]; };
#ifdef WEIGHTS_IN_UNIFORM_BUFFER
layout(std140, binding = 2) uniform Weights { vec4 weights[4096]; };
#else
layout(std430, binding = 2) readonly buffer Weights { vec4 weights[]; };
#endif
layout(std430, binding = 3) readonly buffer Bias { vec4 bias[]; };
layout(std430, binding = 4) readonly buffer Residual { vec4 residual[]; };
layout(std430, binding = 5) writeonly buffer Output { vec4 outputs[]; };
layout(push_constant) uniform Push { uint group_base; } pc;

vec4 acc[V * P];
vec4 row[ROW];

// acc[v][p] += sum_kw Wt[tap(kd,kh,kw)][p] * row[v + kw], Wt a mat4 stored as 4 columns
// (column j = the 4 output channels' weights for input lane j).
void accumulateRow(uint weight_base) {
  [[unroll]] for (int kw = 0; kw < K; ++kw) {
    [[unroll]] for (int p = 0; p < P; ++p) {
      const uint wi = weight_base + uint((kw * P + p) * 4);
      const vec4 c0 = weights[wi], c1 = weights[wi + 1], c2 = weights[wi + 2], c3 = weights[wi + 3];
      [[unroll]] for (int v = 0; v < V; ++v) {
        const vec4 x = row[v + kw];
        acc[v * P + p] += c0 * x.x + c1 * x.y + c2 * x.z + c3 * x.w;
      }
    }
  }
}

void main() {
  const uint lane = gl_GlobalInvocationID.x;
  const int w0 = int(lane % uint(TILES_W)) * V;
  const int h = int((lane / uint(TILES_W)) % uint(H));
  const int d = int(lane / uint(TILES_W * H));
  if (d >= D) return;
  const uint group = gl_WorkGroupID.y;          // within this dispatch's weight binding
  const uint out_group = pc.group_base + group;  // global output-pack group
  const uint n = gl_WorkGroupID.z;               // sample within the batch
  const uint group_weights = group * uint(GROUP_STRIDE);

  [[unroll]] for (int i = 0; i < V * P; ++i) acc[i] = vec4(0.0);

  for (int c = 0; c < A_PACKS; ++c) {
    const uint plane = (n * uint(A_PACKS) + uint(c)) * uint(AD);
    TAP_LOOP_ATTRIBUTE for (int kd = 0; kd < K; ++kd) {
      const int sd = d + kd - PAD;
      const bool d_in = sd >= 0 && sd < D;
      const int ad = A_UPSAMPLED != 0 ? (sd >> 1) : sd;
      TAP_LOOP_ATTRIBUTE for (int kh = 0; kh < K; ++kh) {
        const int sh = h + kh - PAD;
        const bool dh_in = d_in && sh >= 0 && sh < H;
        const int ah = A_UPSAMPLED != 0 ? (sh >> 1) : sh;
        const uint line = ((plane + uint(ad)) * uint(AH) + uint(ah)) * uint(AW);
        if (A_UPSAMPLED != 0 && K == 3 && (V % 2) == 0) {
          // w0 is even, so fine positions w0-1+i map to coarse w0/2 - 1 + (i+1)/2.
          vec4 coarse[ROW / 2 + 1];
          [[unroll]] for (int j = 0; j < ROW / 2 + 1; ++j) {
            const int sw = w0 / 2 - 1 + j;
            coarse[j] = (dh_in && sw >= 0 && sw < AW) ? a_in[line + uint(sw)] : vec4(0.0);
          }
          [[unroll]] for (int i = 0; i < ROW; ++i) {
            const int sw = w0 - PAD + i;
            row[i] = (sw >= 0 && sw < W) ? coarse[(i + 1) / 2] : vec4(0.0);
          }
        } else {
          [[unroll]] for (int i = 0; i < ROW; ++i) {
            const int sw = w0 - PAD + i;
            const int aw = A_UPSAMPLED != 0 ? (sw >> 1) : sw;
            row[i] = (dh_in && sw >= 0 && sw < W) ? a_in[line + uint(aw)] : vec4(0.0);
          }
        }
        accumulateRow(group_weights + uint(((c * TAPS + (kd * K + kh) * K) * P) * 4));
      }
    }
  }
  for (int c = 0; c < B_PACKS; ++c) {
    const uint plane = (n * uint(B_PACKS) + uint(c)) * uint(D);
    TAP_LOOP_ATTRIBUTE for (int kd = 0; kd < K; ++kd) {
      const int sd = d + kd - PAD;
      const bool d_in = sd >= 0 && sd < D;
      TAP_LOOP_ATTRIBUTE for (int kh = 0; kh < K; ++kh) {
        const int sh = h + kh - PAD;
        const bool dh_in = d_in && sh >= 0 && sh < H;
        const uint line = ((plane + uint(sd)) * uint(H) + uint(sh)) * uint(W);
        [[unroll]] for (int i = 0; i < ROW; ++i) {
          const int sw = w0 - PAD + i;
          row[i] = (dh_in && sw >= 0 && sw < W) ? b_in[line + uint(sw)] : vec4(0.0);
        }
        accumulateRow(group_weights + uint((((A_PACKS + c) * TAPS + (kd * K + kh) * K) * P) * 4));
      }
    }
  }

  [[unroll]] for (int p = 0; p < P; ++p) {
    const uint pack = out_group * uint(P) + uint(p);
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
