// Winograd F(4x4x4, 3x3x3), stage 1 of 3: the input transform. Per axis the 6 inputs
// d_0..d_5 starting at 4t-1 become B^T d; in 3D B^T applies along W, H and D of the 6x6x6
// block, so each 4x4x4 output tile becomes 216 transform-domain points per input channel.
// Interpolation points 0, 1, -1, 2, -1/2 and infinity (with 2 instead of -1/2 the 3D error
// in fp32 reached 1.6e-4 at 256 channels, against 2.8e-5 with this set); the rows of B^T
// are scaled to integers, their reciprocal scales live in the host's G.
//
// Included by unet_winograd_input.comp and unet_winograd_input_wide.comp (unet_vec4_store.glsl).
//
// One lane: one tile of one input pack. The dispatch covers one source tensor (A, or the
// concatenated B) at pack offset `first_pack` of the concatenated input. Output layout
// [tile block][input pack c][q / 4][tile in block][q % 4] vec4, tile = sample * TILES + tile
// in sample, blocks of MR tiles (the GEMM's register tile). So a lane writes its points
// four at a time into one whole 64-byte line, and a GEMM lane reads its MR tiles of one
// point 64 bytes apart. (With [q][c][tile] the 8 lanes of a store filled 2 lines and every
// store began new ones: this stage ran 1.4x slower, store-bound; with [tile][c][q] the GEMM
// ran over 2x slower.)
//
// Shapes come in push constants, not specialization constants, so the layers share one
// pipeline per workgroup size: llvmpipe JIT-compiles each pipeline at its first dispatch
// (about 2 s for this one, mostly LLVM's register allocation over the 216 live vec4) and
// keeps the code only in the Mesa shader cache, so every per-layer variant was paid again
// on each machine's first network run.
//
// The loads are branch-free (a clamped index and a select): as `inside ? imageLoad : 0`
// each of the 216 was a masked branch, and the JIT took 1.6x as long for the same speed.
layout(local_size_x_id = 0) in;

layout(binding = 0, rgba32f) uniform readonly imageBuffer source;
layout(std430, binding = 1) writeonly buffer Transformed { Vec4Store transformed[]; };
layout(push_constant) uniform Push {
  uint source_packs;
  uint first_pack;   // of this source within the concatenated input
  uint in_packs;     // of the concatenated input
  int D, H, W;       // the input's (and the output's) edges
  uint MR;           // tiles per GEMM lane block
} pc;

vec4 block[216];  // [a][b][c] over (d, h, w)

// B^T of the 6-point transform.
void transformLine(int base, int stride) {
  const vec4 x0 = block[base], x1 = block[base + stride], x2 = block[base + 2 * stride];
  const vec4 x3 = block[base + 3 * stride], x4 = block[base + 4 * stride], x5 = block[base + 5 * stride];
  block[base] = 2.0 * (x0 + x4 - 2.0 * x2) + 3.0 * (x1 - x3);
  block[base + stride] = 2.0 * (x1 - x4) + 5.0 * x2 + x3;
  block[base + 2 * stride] = 2.0 * (x1 + x4) + x2 - 5.0 * x3;
  block[base + 3 * stride] = 2.0 * (x4 - x2) + x3 - x1;
  block[base + 4 * stride] = 2.0 * (x3 - x1) + x2 - x4;
  block[base + 5 * stride] = 2.0 * (x1 + x5 - 2.0 * x3) + 3.0 * (x2 - x4);
}

void main() {
  const int D = pc.D, H = pc.H, W = pc.W;
  const int TD = (D + 3) / 4, TH = (H + 3) / 4, TW = (W + 3) / 4;
  const int TILES = TD * TH * TW;
  const uint t = gl_GlobalInvocationID.x;
  if (t >= uint(TILES)) return;
  const uint pack = gl_WorkGroupID.y, n = gl_WorkGroupID.z;
  const int tw = int(t % uint(TW)), th = int((t / uint(TW)) % uint(TH)), td = int(t / uint(TW * TH));
  const int d0 = 4 * td - 1, h0 = 4 * th - 1, w0 = 4 * tw - 1;
  const int plane = int((n * pc.source_packs + pack) * uint(D));
  [[unroll]] for (int a = 0; a < 6; ++a) {
    const int sd = d0 + a;
    [[unroll]] for (int b = 0; b < 6; ++b) {
      const int sh = h0 + b;
      const bool dh_in = sd >= 0 && sd < D && sh >= 0 && sh < H;
      const int line = ((plane + sd) * H + sh) * W;
      [[unroll]] for (int c = 0; c < 6; ++c) {
        const int sw = w0 + c;
        const bool inside = dh_in && sw >= 0 && sw < W;
        const vec4 v = imageLoad(source, inside ? line + sw : 0);
        block[(a * 6 + b) * 6 + c] = inside ? v : vec4(0.0);
      }
    }
  }
  // Loops of at most 6 iterations: NIR unrolls those whatever their body, so every block
  // index is a constant and the block stays in registers and stack slots.
  [[unroll]] for (int i = 0; i < 6; ++i) {
    [[unroll]] for (int j = 0; j < 6; ++j) transformLine((i * 6 + j) * 6, 1);  // along W
  }
  [[unroll]] for (int i = 0; i < 6; ++i) {
    [[unroll]] for (int j = 0; j < 6; ++j) transformLine(i * 36 + j, 6);  // along H
  }
  [[unroll]] for (int i = 0; i < 6; ++i) {
    [[unroll]] for (int j = 0; j < 6; ++j) transformLine(i * 6 + j, 36);  // along D
  }

  const uint tile = n * uint(TILES) + t;
  const uint row = pc.first_pack + pack;
  [[unroll]] for (int a = 0; a < 6; ++a) {
    [[unroll]] for (int b = 0; b < 6; ++b) {
      [[unroll]] for (int c = 0; c < 6; ++c) {
        const int q = (a * 6 + b) * 6 + c;
        transformed[(((tile / pc.MR * pc.in_packs + row) * 54u + uint(q / 4)) * pc.MR + tile % pc.MR) * 4u + uint(q % 4)] =
            toStored(block[q]);
      }
    }
  }
}
