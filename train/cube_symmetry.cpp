#include "train/cube_symmetry.h"

#include "core/error.h"
#include "train/patch_file.h"

namespace nvd::train {

namespace {

constexpr std::array<std::array<int, 3>, 6> kPermutations{
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

// For every output voxel (C order), the flat index of the input voxel it reads.
template <class Visit>
void forEachSourceVoxel(const CubeSymmetry& s, Visit visit) {
  constexpr int E = kPatchEdge;
  std::array<int, 3> o{};
  int out = 0;
  for (o[0] = 0; o[0] < E; ++o[0])
    for (o[1] = 0; o[1] < E; ++o[1])
      for (o[2] = 0; o[2] < E; ++o[2], ++out) {
        const std::array<int, 3> i = s.sourceVoxel(o, E);
        visit(out, (i[0] * E + i[1]) * E + i[2]);
      }
}

}  // namespace

CubeSymmetry CubeSymmetry::fromIndex(int index) {
  if (index < 0 || index >= kCount) throw Error("cube symmetry index " + std::to_string(index) + " is not in [0, 48)");
  CubeSymmetry s;
  s.axis = kPermutations[size_t(index / 8)];
  for (int a = 0; a < 3; ++a) s.flip[size_t(a)] = ((index % 8) >> a) & 1;
  return s;
}

std::array<int, 3> CubeSymmetry::sourceVoxel(const std::array<int, 3>& out, int edge) const {
  std::array<int, 3> in{};
  for (int a = 0; a < 3; ++a)
    in[size_t(axis[size_t(a)])] = flip[size_t(a)] ? edge - 1 - out[size_t(a)] : out[size_t(a)];
  return in;
}

std::array<double, 3> CubeSymmetry::apply(const std::array<double, 3>& p) const {
  std::array<double, 3> q{};
  for (int a = 0; a < 3; ++a) q[size_t(a)] = (flip[size_t(a)] ? -1.0 : 1.0) * p[size_t(axis[size_t(a)])];
  return q;
}

void transformPatchFeatures(const CubeSymmetry& symmetry, const float* in, float* out) {
  const float* d = in;
  float* d_out = out;
  std::array<const float*, 3> g_source{};
  std::array<float, 3> g_sign{};
  for (int a = 0; a < 3; ++a) {
    g_source[size_t(a)] = in + size_t(1 + symmetry.axis[size_t(a)]) * kPatchVoxelCount;
    g_sign[size_t(a)] = symmetry.flip[size_t(a)] ? -1.f : 1.f;
  }
  float* gx = out + kPatchVoxelCount;
  float* gy = gx + kPatchVoxelCount;
  float* gz = gy + kPatchVoxelCount;
  forEachSourceVoxel(symmetry, [&](int o, int i) {
    d_out[o] = d[i];
    gx[o] = g_sign[0] * g_source[0][i];
    gy[o] = g_sign[1] * g_source[1][i];
    gz[o] = g_sign[2] * g_source[2][i];
  });
}

void transformPatchFlags(const CubeSymmetry& symmetry, const uint8_t* in, uint8_t* out) {
  forEachSourceVoxel(symmetry, [&](int o, int i) { out[o] = in[i]; });
}

}  // namespace nvd::train
