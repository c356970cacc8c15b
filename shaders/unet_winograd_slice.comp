#version 450
#extension GL_EXT_control_flow_attributes : require
// Winograd F(2x2x2, 3x3x3) convolution (stride 1, zero padding 1) on pack4 activations, one
// input pack per dispatch. Per axis, with d the 4 inputs starting at 2t-1 and g the 3 taps:
//   y = A^T [(G g) . (B^T d)],  B^T d = (d0-d2, d1+d2, d2-d1, d1-d3),
//   G g = (g0, (g0+g1+g2)/2, (g0-g1+g2)/2, g2),  A^T m = (m0+m1+m2, m1-m2-m3);
// in 3D the three transforms apply along each axis of a 4x4x4 tile, so 2x2x2 outputs cost
// 64 point products instead of 8 x 27 taps (3.4x fewer multiply-adds).
//
// One lane: one 2x2x2 output tile x P output packs. It loads the input tile once (64
// per-lane loads, 27 when the input is a half-resolution tensor read upsampled), transforms
// it in registers, multiplies each of the 64 points by the host-transformed weights (a mat4
// per point and output pack) and adds each product straight into the 8 outputs its A^T
// coefficients (0, +1, -1) select. Weight offsets are compile-time constants: the
// dispatch's uniform binding offset selects the (output group, input pack) slice. (On
// llvmpipe 22.3 uniform reads are per-lane gathers even so; unet_conv3d.comp, reading
// through texel buffers, is the faster path there.) Partial sums over input packs go
// through the output buffer (the output transform is linear); the last pack applies the
// epilogue (bias, activation, residual after the activation).
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int D = 1;
layout(constant_id = 2) const int H = 1;
layout(constant_id = 3) const int W = 1;
layout(constant_id = 4) const int IN_PACKS = 1;   // packs of the bound input tensor
layout(constant_id = 5) const int UPSAMPLED = 0;  // input stored at half resolution
layout(constant_id = 6) const int OUT_PACKS = 1;
layout(constant_id = 7) const int P = 1;          // output packs per lane, <= 4
layout(constant_id = 8) const int ACTIVATION = 0;  // 0 none, 1 ReLU, 2 sigmoid
layout(constant_id = 9) const int RESIDUAL = 0;

const int TD = (D + 1) / 2, TH = (H + 1) / 2, TW = (W + 1) / 2;
const int ID = UPSAMPLED != 0 ? D / 2 : D;
const int IH = UPSAMPLED != 0 ? H / 2 : H;
const int IW = UPSAMPLED != 0 ? W / 2 : W;
const uint FIRST = 1u, LAST = 2u;

layout(std430, binding = 0) readonly buffer Input { vec4 inputs[]; };
layout(std140, binding = 1) uniform Weights { vec4 weights[1024]; };  // 64 points x 4 packs x 4 lanes
layout(std430, binding = 2) readonly buffer Bias { vec4 bias[]; };
layout(std430, binding = 3) readonly buffer Residual { vec4 residual[]; };
layout(std430, binding = 4) buffer Output { vec4 outputs[]; };
layout(push_constant) uniform Push {
  uint group;  // output-pack group
  uint pack;   // input pack of the bound tensor
  uint flags;  // FIRST | LAST
} pc;

vec4 tile[64];  // [a][b][c] over (d, h, w)
vec4 acc[8 * P];  // [x][y][z][p]

// A^T's entry (row r, column a): +1, -1 or 0.
int at(int r, int a) {
  return r == 0 ? (a < 3 ? 1 : 0) : (a == 0 ? 0 : (a == 1 ? 1 : -1));
}

void main() {
  const uint lane = gl_GlobalInvocationID.x;
  const int tw = int(lane % uint(TW));
  const int th = int((lane / uint(TW)) % uint(TH));
  const int td = int(lane / uint(TW * TH));
  if (td >= TD) return;
  const uint n = gl_WorkGroupID.z;
  const int d0 = 2 * td - 1, h0 = 2 * th - 1, w0 = 2 * tw - 1;

  const uint plane = (n * uint(IN_PACKS) + pc.pack) * uint(ID);
  if (UPSAMPLED != 0) {
    // Fine positions 2t-1 .. 2t+2 read coarse t-1, t, t, t+1.
    vec4 coarse[27];
    [[unroll]] for (int a = 0; a < 3; ++a) {
      const int sd = td - 1 + a;
      [[unroll]] for (int b = 0; b < 3; ++b) {
        const int sh = th - 1 + b;
        const bool dh_in = sd >= 0 && sd < ID && sh >= 0 && sh < IH;
        const uint line = ((plane + uint(sd)) * uint(IH) + uint(sh)) * uint(IW);
        [[unroll]] for (int c = 0; c < 3; ++c) {
          const int sw = tw - 1 + c;
          coarse[(a * 3 + b) * 3 + c] = (dh_in && sw >= 0 && sw < IW) ? inputs[line + uint(sw)] : vec4(0.0);
        }
      }
    }
    const int coarse_of[4] = int[4](0, 1, 1, 2);
    [[unroll]] for (int a = 0; a < 4; ++a) {
      const bool d_in = d0 + a >= 0 && d0 + a < D;
      [[unroll]] for (int b = 0; b < 4; ++b) {
        const bool dh_in = d_in && h0 + b >= 0 && h0 + b < H;
        [[unroll]] for (int c = 0; c < 4; ++c) {
          const bool in_bounds = dh_in && w0 + c >= 0 && w0 + c < W;
          tile[(a * 4 + b) * 4 + c] =
              in_bounds ? coarse[(coarse_of[a] * 3 + coarse_of[b]) * 3 + coarse_of[c]] : vec4(0.0);
        }
      }
    }
  } else {
    [[unroll]] for (int a = 0; a < 4; ++a) {
      const int sd = d0 + a;
      [[unroll]] for (int b = 0; b < 4; ++b) {
        const int sh = h0 + b;
        const bool dh_in = sd >= 0 && sd < D && sh >= 0 && sh < H;
        const uint line = ((plane + uint(sd)) * uint(H) + uint(sh)) * uint(W);
        [[unroll]] for (int c = 0; c < 4; ++c) {
          const int sw = w0 + c;
          tile[(a * 4 + b) * 4 + c] = (dh_in && sw >= 0 && sw < W) ? inputs[line + uint(sw)] : vec4(0.0);
        }
      }
    }
  }

  // B^T along w, then h, then d (stride 1, 4, 16 in the tile).
  [[unroll]] for (int axis = 0; axis < 3; ++axis) {
    const int stride = axis == 0 ? 1 : (axis == 1 ? 4 : 16);
    [[unroll]] for (int i = 0; i < 16; ++i) {
      // The 16 lines along this axis: the other two indices of the tile.
      const int lo = i % stride, hi = i / stride;
      const int base = hi * stride * 4 + lo;
      const vec4 x0 = tile[base], x1 = tile[base + stride], x2 = tile[base + 2 * stride], x3 = tile[base + 3 * stride];
      tile[base] = x0 - x2;
      tile[base + stride] = x1 + x2;
      tile[base + 2 * stride] = x2 - x1;
      tile[base + 3 * stride] = x1 - x3;
    }
  }

  [[unroll]] for (int i = 0; i < 8 * P; ++i) acc[i] = vec4(0.0);
  [[unroll]] for (int q = 0; q < 64; ++q) {
    const int a = q / 16, b = (q / 4) % 4, c = q % 4;
    const vec4 v = tile[q];
    [[unroll]] for (int p = 0; p < P; ++p) {
      const int wi = (q * P + p) * 4;
      const vec4 m = weights[wi] * v.x + weights[wi + 1] * v.y + weights[wi + 2] * v.z + weights[wi + 3] * v.w;
      [[unroll]] for (int x = 0; x < 2; ++x) {
        [[unroll]] for (int y = 0; y < 2; ++y) {
          [[unroll]] for (int z = 0; z < 2; ++z) {
            const int s = at(x, a) * at(y, b) * at(z, c);
            const int o = ((x * 2 + y) * 2 + z) * P + p;
            if (s == 1) acc[o] += m;
            if (s == -1) acc[o] -= m;
          }
        }
      }
    }
  }

  const bool first = (pc.flags & FIRST) != 0u, last = (pc.flags & LAST) != 0u;
  [[unroll]] for (int p = 0; p < P; ++p) {
    const uint pack = pc.group * uint(P) + uint(p);
    const vec4 bias_p = bias[pack];
    [[unroll]] for (int x = 0; x < 2; ++x) {
      const int od = 2 * td + x;
      [[unroll]] for (int y = 0; y < 2; ++y) {
        const int oh = 2 * th + y;
        const uint line = (((n * uint(OUT_PACKS) + pack) * uint(D) + uint(od)) * uint(H) + uint(oh)) * uint(W);
        [[unroll]] for (int z = 0; z < 2; ++z) {
          const int ow = 2 * tw + z;
          if (od < D && oh < H && ow < W) {
            const uint o = line + uint(ow);
            vec4 result = acc[((x * 2 + y) * 2 + z) * P + p];
            if (!first) result += outputs[o];
            if (last) {
              result += bias_p;
              if (ACTIVATION == 1) result = max(result, vec4(0.0));
              if (ACTIVATION == 2) result = vec4(1.0) / (vec4(1.0) + exp(-result));
              if (RESIDUAL != 0) result += residual[o];
            }
            outputs[o] = result;
          }
        }
      }
    }
  }
}
