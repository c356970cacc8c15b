// Winograd F(4x4x4, 3x3x3), stage 3 of 3: the output transform and the conv epilogue. Per
// axis the 6 products m_0..m_5 of a tile give its 4 outputs A^T m with
//   A^T = [1 1 1 1 1 0; 0 1 -1 2 -1/2 0; 0 1 1 4 1/4 0; 0 1 -1 8 -1/8 1]
// (points 0, 1, -1, 2, -1/2, infinity; see unet_winograd_input.glsl), along W, H and D.
// Then out = act(y + bias) + residual, written where the tile lies inside the output.
// Included by unet_winograd_output.comp and unet_winograd_output_wide.comp (unet_vec4_store.glsl).
//
// One lane: one tile of one output pack.
// The shape comes in push constants so layers share pipelines (see unet_winograd_input.glsl).
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int ACTIVATION = 0;  // 0 none, 1 ReLU, 2 sigmoid
layout(constant_id = 2) const int RESIDUAL = 0;

layout(binding = 0, rgba32f) uniform readonly imageBuffer products;  // [q][out pack][tile]
layout(std430, binding = 1) readonly buffer Bias { vec4 bias[]; };
layout(binding = 2, rgba32f) uniform readonly imageBuffer residual;
layout(std430, binding = 3) writeonly buffer Output { Vec4Store outputs[]; };
layout(push_constant) uniform Push {
  uint pitch;  // texels per (point, pack) row
  int OUT_PACKS;
  int D, H, W;  // the output's edges
} pc;

vec4 result[64];  // [x][y][z] over (d, h, w)

void inverse(vec4 x0, vec4 x1, vec4 x2, vec4 x3, vec4 x4, vec4 x5, out vec4 y0, out vec4 y1, out vec4 y2, out vec4 y3) {
  const vec4 s = x1 + x2, d = x1 - x2;
  y0 = s + x0 + x3 + x4;
  y1 = d + 2.0 * x3 - 0.5 * x4;
  y2 = s + 4.0 * x3 + 0.25 * x4;
  y3 = d + 8.0 * x3 - 0.125 * x4 + x5;
}

// A^T[x][a]: the weight of point a in output x along one axis.
float inverseWeight(int x, int a) {
  return a == 0 ? (x == 0 ? 1.0 : 0.0)
       : a == 1 ? 1.0
       : a == 2 ? (x % 2 == 0 ? 1.0 : -1.0)
       : a == 3 ? (x == 0 ? 1.0 : x == 1 ? 2.0 : x == 2 ? 4.0 : 8.0)
       : a == 4 ? (x == 0 ? 1.0 : x == 1 ? -0.5 : x == 2 ? 0.25 : -0.125)
       : (x == 3 ? 1.0 : 0.0);
}

void main() {
  const int D = pc.D, H = pc.H, W = pc.W, OUT_PACKS = pc.OUT_PACKS;
  const int TD = (D + 3) / 4, TH = (H + 3) / 4, TW = (W + 3) / 4;
  const int TILES = TD * TH * TW;
  const uint t = gl_GlobalInvocationID.x;
  if (t >= uint(TILES)) return;
  const uint pack = gl_WorkGroupID.y, n = gl_WorkGroupID.z;
  const uint tile = n * uint(TILES) + t;
  // One D-plane a of points at a time: transform it along W and H, then add it into the
  // outputs with its A^T column (the D transform is a sum over a). 64 + 24 live vec4
  // instead of the 216 + 144 + 96 of three whole passes, which overflowed L1 as stack.
  // Loops of at most 6 iterations (see unet_winograd_input.glsl): constant array indices.
  [[unroll]] for (int e = 0; e < 64; ++e) result[e] = vec4(0.0);
  [[unroll]] for (int a = 0; a < 6; ++a) {
    vec4 along_w[24];  // [b][z]
    [[unroll]] for (int b = 0; b < 6; ++b) {
      vec4 m[6];
      [[unroll]] for (int c = 0; c < 6; ++c) {
        const int q = (a * 6 + b) * 6 + c;
        m[c] = imageLoad(products, int((uint(q) * uint(OUT_PACKS) + pack) * pc.pitch + tile));
      }
      inverse(m[0], m[1], m[2], m[3], m[4], m[5], along_w[b * 4], along_w[b * 4 + 1], along_w[b * 4 + 2],
              along_w[b * 4 + 3]);
    }
    [[unroll]] for (int z = 0; z < 4; ++z) {
      vec4 h[4];
      inverse(along_w[z], along_w[4 + z], along_w[8 + z], along_w[12 + z], along_w[16 + z], along_w[20 + z], h[0],
              h[1], h[2], h[3]);
      [[unroll]] for (int x = 0; x < 4; ++x) {
        const float weight = inverseWeight(x, a);
        if (weight != 0.0) {
          [[unroll]] for (int y = 0; y < 4; ++y) result[(x * 4 + y) * 4 + z] += weight * h[y];
        }
      }
    }
  }

  const int tw = int(t % uint(TW)), th = int((t / uint(TW)) % uint(TH)), td = int(t / uint(TW * TH));
  const vec4 bias_p = bias[pack];
  [[unroll]] for (int x = 0; x < 4; ++x) {
    const int od = 4 * td + x;
    [[unroll]] for (int y = 0; y < 4; ++y) {
      const int oh = 4 * th + y;
      [[unroll]] for (int z = 0; z < 4; ++z) {
        const int ow = 4 * tw + z;
        if (od < D && oh < H && ow < W) {
          const int o = (((int(n) * OUT_PACKS + int(pack)) * D + od) * H + oh) * W + ow;
          vec4 value = result[(x * 4 + y) * 4 + z] + bias_p;
          if (ACTIVATION == 1) value = max(value, vec4(0.0));
          if (ACTIVATION == 2) value = vec4(1.0) / (vec4(1.0) + exp(-value));
          if (RESIDUAL != 0) value += imageLoad(residual, o);
          outputs[o] = toStored(value);
        }
      }
    }
  }
}
