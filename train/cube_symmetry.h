#pragma once
// Training augmentation: the 48 symmetries of the cube (6 axis permutations x 8 mirrorings).
// Finding the boundary is equivariant under them: rotating or mirroring the part rotates or
// mirrors its distance field, its direction field and its boundary alike. So a symmetry moves
// every voxel of a patch, and the direction channels (gx, gy, gz) are permuted and negated the
// same way the axes are, which keeps g pointing at the same surface point.
//
// As a map of space (centred voxel coordinates), symmetry S sends p to p' with
//   p'[a] = (flip[a] ? -1 : 1) * p[axis[a]],
// so output voxel o reads input voxel i with i[axis[a]] = flip[a] ? E-1-o[a] : o[a], and the
// output direction is g'[a] = (flip[a] ? -1 : 1) * g[axis[a]].
#include <array>
#include <cstdint>

namespace nvd::train {

struct CubeSymmetry {
  static constexpr int kCount = 48;

  std::array<int, 3> axis{0, 1, 2};  // output axis a is input axis axis[a]
  std::array<bool, 3> flip{false, false, false};

  // index in [0, 48): permutation index / 8 (lexicographic), mirror bits index % 8; 0 = identity.
  static CubeSymmetry fromIndex(int index);

  // The input voxel that output voxel `out` of an edge-`edge` cube takes its values from.
  std::array<int, 3> sourceVoxel(const std::array<int, 3>& out, int edge) const;
  // The point p' = S p of the centred coordinates p (used by the tests and for directions).
  std::array<double, 3> apply(const std::array<double, 3>& p) const;
};

// One 32^3 patch: features channel-major [4][32][32][32] (d, gx, gy, gz), flags [32^3].
// `in` and `out` must not overlap.
void transformPatchFeatures(const CubeSymmetry& symmetry, const float* in, float* out);
void transformPatchFlags(const CubeSymmetry& symmetry, const uint8_t* in, uint8_t* out);

}  // namespace nvd::train
