#version 450
#extension GL_EXT_control_flow_attributes : require
// Direct 3D convolution, one or a few input packs per dispatch (see unet_conv3d.glsl for the layout
// and the lane tile). Why a dispatch per (output group, input pack): llvmpipe turns a
// uniform-buffer load into one scalar load + broadcast only when its offset is a
// compile-time constant; otherwise it gathers per lane, and the weight loads then cost more
// than the FMAs. Here the dispatch's binding offset selects the weights of its (group, pack),
// every loop is unrolled, so every weight offset is a constant. Partial sums go through the
// output buffer: the first pack's dispatch starts from zero, the last applies the epilogue
// (bias, activation, residual).
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int D = 1;
layout(constant_id = 2) const int H = 1;
layout(constant_id = 3) const int W = 1;
layout(constant_id = 4) const int K = 3;
layout(constant_id = 5) const int IN_PACKS = 1;   // packs of the bound input tensor
layout(constant_id = 6) const int UPSAMPLED = 0;  // input stored at half resolution
layout(constant_id = 7) const int OUT_PACKS = 1;
layout(constant_id = 8) const int P = 1;
layout(constant_id = 9) const int V = 1;
layout(constant_id = 10) const int ACTIVATION = 0;  // 0 none, 1 ReLU, 2 sigmoid
layout(constant_id = 11) const int RESIDUAL = 0;
layout(constant_id = 12) const int PACKS_PER_DISPATCH = 1;  // consecutive input packs, <= 4
layout(constant_id = 13) const int SLICE_STRIDE = 1;        // vec4 between packs' weights

const int PAD = K / 2;
const int ROW = V + K - 1;
const int TILES_W = (W + V - 1) / V;
const int ID = UPSAMPLED != 0 ? D / 2 : D;
const int IH = UPSAMPLED != 0 ? H / 2 : H;
const int IW = UPSAMPLED != 0 ? W / 2 : W;
const uint FIRST = 1u, LAST = 2u;

layout(std430, binding = 0) readonly buffer Input { vec4 inputs[]; };
layout(std140, binding = 1) uniform Weights { vec4 weights[1728]; };  // 4 x 27 taps x 4 packs x 4
layout(std430, binding = 2) readonly buffer Bias { vec4 bias[]; };
layout(std430, binding = 3) readonly buffer Residual { vec4 residual[]; };
layout(std430, binding = 4) buffer Output { vec4 outputs[]; };
layout(push_constant) uniform Push {
  uint group;  // output-pack group
  uint pack;   // first input pack of the bound tensor
  uint flags;  // FIRST | LAST
} pc;

vec4 acc[V * P];
vec4 row[ROW];

void main() {
  const uint lane = gl_GlobalInvocationID.x;
  const int w0 = int(lane % uint(TILES_W)) * V;
  const int h = int((lane / uint(TILES_W)) % uint(H));
  const int d = int(lane / uint(TILES_W * H));
  if (d >= D) return;
  const uint n = gl_WorkGroupID.z;

  [[unroll]] for (int p = 0; p < P; ++p) {
    const uint line = (((n * uint(OUT_PACKS) + pc.group * uint(P) + uint(p)) * uint(D) + uint(d)) * uint(H) + uint(h)) * uint(W);
    [[unroll]] for (int v = 0; v < V; ++v)
      acc[v * P + p] = ((pc.flags & FIRST) == 0u && w0 + v < W) ? outputs[line + uint(w0 + v)] : vec4(0.0);
  }

  [[unroll]] for (int cc = 0; cc < PACKS_PER_DISPATCH; ++cc) {
  const uint plane = (n * uint(IN_PACKS) + pc.pack + uint(cc)) * uint(ID);
  [[unroll]] for (int kd = 0; kd < K; ++kd) {
    const int sd = d + kd - PAD;
    const bool d_in = sd >= 0 && sd < D;
    const int id = UPSAMPLED != 0 ? (sd >> 1) : sd;
    [[unroll]] for (int kh = 0; kh < K; ++kh) {
      const int sh = h + kh - PAD;
      const bool dh_in = d_in && sh >= 0 && sh < H;
      const int ih = UPSAMPLED != 0 ? (sh >> 1) : sh;
      const uint line = ((plane + uint(id)) * uint(IH) + uint(ih)) * uint(IW);
      if (UPSAMPLED != 0 && K == 3 && (V % 2) == 0) {
        // w0 is even, so fine positions w0-1+i map to coarse w0/2 - 1 + (i+1)/2.
        vec4 coarse[ROW / 2 + 1];
        [[unroll]] for (int j = 0; j < ROW / 2 + 1; ++j) {
          const int sw = w0 / 2 - 1 + j;
          coarse[j] = (dh_in && sw >= 0 && sw < IW) ? inputs[line + uint(sw)] : vec4(0.0);
        }
        [[unroll]] for (int i = 0; i < ROW; ++i) {
          const int sw = w0 - PAD + i;
          row[i] = (sw >= 0 && sw < W) ? coarse[(i + 1) / 2] : vec4(0.0);
        }
      } else {
        [[unroll]] for (int i = 0; i < ROW; ++i) {
          const int sw = w0 - PAD + i;
          const int iw = UPSAMPLED != 0 ? (sw >> 1) : sw;
          row[i] = (dh_in && sw >= 0 && sw < W) ? inputs[line + uint(iw)] : vec4(0.0);
        }
      }
      [[unroll]] for (int kw = 0; kw < K; ++kw) {
        [[unroll]] for (int p = 0; p < P; ++p) {
          const int wi = cc * SLICE_STRIDE + ((((kd * K + kh) * K + kw) * P) + p) * 4;
          const vec4 c0 = weights[wi], c1 = weights[wi + 1], c2 = weights[wi + 2], c3 = weights[wi + 3];
          [[unroll]] for (int v = 0; v < V; ++v) {
            const vec4 x = row[v + kw];
            acc[v * P + p] += c0 * x.x + c1 * x.y + c2 * x.z + c3 * x.w;
          }
        }
      }
    }
  }

  }

  const bool last = (pc.flags & LAST) != 0u;
  [[unroll]] for (int p = 0; p < P; ++p) {
    const uint pack = pc.group * uint(P) + uint(p);
    const vec4 b = bias[pack];
    const uint line = (((n * uint(OUT_PACKS) + pack) * uint(D) + uint(d)) * uint(H) + uint(h)) * uint(W);
    [[unroll]] for (int v = 0; v < V; ++v) {
      if (w0 + v < W) {
        const uint o = line + uint(w0 + v);
        vec4 y = acc[v * P + p];
        if (last) {
          y += b;
          if (ACTIVATION == 1) y = max(y, vec4(0.0));
          if (ACTIVATION == 2) y = vec4(1.0) / (vec4(1.0) + exp(-y));
          if (RESIDUAL != 0) y += residual[o];
        }
        outputs[o] = y;
      }
    }
  }
}
