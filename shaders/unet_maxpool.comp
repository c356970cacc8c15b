#version 450
// 2x2x2 max-pool, stride 2, on pack4 activations [batch][packs][D][H][W] vec4 (D, H, W the
// input's even edges); one lane per output voxel and pack, batch = workgroup z.
layout(local_size_x_id = 0) in;
layout(constant_id = 1) const int D = 2;
layout(constant_id = 2) const int H = 2;
layout(constant_id = 3) const int W = 2;
layout(constant_id = 4) const int PACKS = 1;

const int OD = D / 2, OH = H / 2, OW = W / 2;

layout(std430, binding = 0) readonly buffer Input { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Output { vec4 outputs[]; };

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= uint(PACKS * OD * OH * OW)) return;
  const uint n = gl_WorkGroupID.z;
  const int w = int(i % uint(OW));
  const int h = int((i / uint(OW)) % uint(OH));
  const int d = int((i / uint(OW * OH)) % uint(OD));
  const uint pack = i / uint(OW * OH * OD);
  const uint plane = (n * uint(PACKS) + pack) * uint(D);
  vec4 m = vec4(-3.402823466e38);
  for (int dd = 0; dd < 2; ++dd)
    for (int hh = 0; hh < 2; ++hh) {
      const uint line = ((plane + uint(2 * d + dd)) * uint(H) + uint(2 * h + hh)) * uint(W) + uint(2 * w);
      m = max(m, max(inputs[line], inputs[line + 1]));
    }
  outputs[n * uint(PACKS * OD * OH * OW) + i] = m;
}
