// Winograd F(4x4x4, 3x3x3), stage 3 of 3: the output transform and the conv epilogue. Per
// axis the 6 products m_0..m_5 of a tile give its 4 outputs A^T m with
//   A^T = [1 1 1 1 1 0; 0 1 -1 2 -1/2 0; 0 1 1 4 1/4 0; 0 1 -1 8 -1/8 1]
// (points 0, 1, -1, 2, -1/2, infinity; see unet_winograd_input.comp), along W, H, then D.
// Then out = act(y + bias) + residual, written where the tile lies inside the output.
// Included by unet_winograd_output.comp and unet_winograd_output_wide.comp (unet_vec4_store.glsl).
//
// One lane: one tile of one output pack.
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int D = 1;
layout(constant_id = 2) const int H = 1;
layout(constant_id = 3) const int W = 1;
layout(constant_id = 4) const int OUT_PACKS = 1;
layout(constant_id = 5) const int ACTIVATION = 0;  // 0 none, 1 ReLU, 2 sigmoid
layout(constant_id = 6) const int RESIDUAL = 0;

const int TD = (D + 3) / 4, TH = (H + 3) / 4, TW = (W + 3) / 4;
const int TILES = TD * TH * TW;

layout(binding = 0, rgba32f) uniform readonly imageBuffer products;  // [q][out pack][tile]
layout(std430, binding = 1) readonly buffer Bias { vec4 bias[]; };
layout(binding = 2, rgba32f) uniform readonly imageBuffer residual;
layout(std430, binding = 3) writeonly buffer Output { Vec4Store outputs[]; };
layout(push_constant) uniform Push { uint pitch; } pc;  // texels per (point, pack) row

vec4 m[216];      // [a][b][c] over (d, h, w), 6 points each
vec4 along_w[144];  // [a][b][z]
vec4 along_h[96];   // [a][y][z]

void inverse(vec4 x0, vec4 x1, vec4 x2, vec4 x3, vec4 x4, vec4 x5, out vec4 y0, out vec4 y1, out vec4 y2, out vec4 y3) {
  const vec4 s = x1 + x2, d = x1 - x2;
  y0 = s + x0 + x3 + x4;
  y1 = d + 2.0 * x3 - 0.5 * x4;
  y2 = s + 4.0 * x3 + 0.25 * x4;
  y3 = d + 8.0 * x3 - 0.125 * x4 + x5;
}

void main() {
  const uint t = gl_GlobalInvocationID.x;
  if (t >= uint(TILES)) return;
  const uint pack = gl_WorkGroupID.y, n = gl_WorkGroupID.z;
  const uint tile = n * uint(TILES) + t;
  // Loops of at most 6 iterations (see unet_winograd_input.comp): constant array indices.
  [[unroll]] for (int a = 0; a < 6; ++a) {
    [[unroll]] for (int b = 0; b < 6; ++b) {
      [[unroll]] for (int c = 0; c < 6; ++c) {
        const int q = (a * 6 + b) * 6 + c;
        m[q] = imageLoad(products, int((uint(q) * uint(OUT_PACKS) + pack) * pc.pitch + tile));
      }
    }
  }
  [[unroll]] for (int a = 0; a < 6; ++a) {
    [[unroll]] for (int b = 0; b < 6; ++b) {  // the line runs over c (W)
      const int i = a * 6 + b, l = i * 6;
      inverse(m[l], m[l + 1], m[l + 2], m[l + 3], m[l + 4], m[l + 5], along_w[i * 4], along_w[i * 4 + 1],
              along_w[i * 4 + 2], along_w[i * 4 + 3]);
    }
  }
  [[unroll]] for (int a = 0; a < 6; ++a) {
    [[unroll]] for (int z = 0; z < 4; ++z) {  // the line runs over b (H)
      const int l = a * 24 + z;
      inverse(along_w[l], along_w[l + 4], along_w[l + 8], along_w[l + 12], along_w[l + 16], along_w[l + 20],
              along_h[a * 16 + z], along_h[a * 16 + 4 + z], along_h[a * 16 + 8 + z], along_h[a * 16 + 12 + z]);
    }
  }
  const int tw = int(t % uint(TW)), th = int((t / uint(TW)) % uint(TH)), td = int(t / uint(TW * TH));
  const vec4 bias_p = bias[pack];
  [[unroll]] for (int yz = 0; yz < 4; ++yz) {
   [[unroll]] for (int zz = 0; zz < 4; ++zz) {  // the line runs over a (D)
    const int i = yz * 4 + zz;
    vec4 y[4];
    inverse(along_h[i], along_h[16 + i], along_h[32 + i], along_h[48 + i], along_h[64 + i], along_h[80 + i], y[0], y[1],
            y[2], y[3]);
    const int oh = 4 * th + i / 4, ow = 4 * tw + i % 4;
    [[unroll]] for (int x = 0; x < 4; ++x) {
      const int od = 4 * td + x;
      if (od < D && oh < H && ow < W) {
        const int o = (((int(n) * OUT_PACKS + int(pack)) * D + od) * H + oh) * W + ow;
        vec4 result = y[x] + bias_p;
        if (ACTIVATION == 1) result = max(result, vec4(0.0));
        if (ACTIVATION == 2) result = vec4(1.0) / (vec4(1.0) + exp(-result));
        if (RESIDUAL != 0) result += imageLoad(residual, o);
        outputs[o] = toStored(result);
      }
    }
   }
  }
}
