#pragma once
// Training patches of one synthetic part (`.nvdp`, written by `nvd dataset`, read by
// `nvd-train`): 32^3 windows of the R^3 grid, each with the network's input exactly as
// inference computes it (d, gx, gy, gz from the sampled cloud), the ground-truth boundary
// flags and the analytic rule's flags at the same nodes (the baseline every validation
// report stands next to).
//
// File layout (little-endian):
//   0   8  magic "NVDPATCH"
//   8   4  u32 format version = 1
//   12  4  u32 patch edge (32)
//   16  4  u32 patch count
//   20  4  u32 grid resolution R
//   24  8  u64 generator seed of the part
//   32  4  f32 noise sigma of the sampled points, as a fraction of the frame diagonal
//   36  4  f32 band (the loss and F1 are taken over voxels with d <= band)
//   40  8  u64 FNV-1a 64 of every byte after the 64-byte header
//   48 16  zero
//   then per patch: i32 origin[3] (global node of local voxel (0,0,0)), the features as
//   IEEE half floats in channel-major C order [4][32][32][32], then the boundary flags and
//   the analytic flags, each bit-packed (voxel v = (i*32+j)*32+k in bit v%8 of byte v/8).
// fp16 keeps d to 5e-4 relative and g to 5e-4, well under the UDF's own error.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace nvd::train {

constexpr int kPatchEdge = 32;
constexpr int kPatchVoxelCount = kPatchEdge * kPatchEdge * kPatchEdge;
constexpr int kFeatureChannels = 4;

struct TrainingPatch {
  std::array<int32_t, 3> origin{0, 0, 0};
  std::vector<float> features;   // kFeatureChannels * kPatchVoxelCount, channel-major
  std::vector<uint8_t> boundary;  // kPatchVoxelCount, 0/1 ground truth
  std::vector<uint8_t> analytic;  // kPatchVoxelCount, 0/1 analytic rule
};

struct PatchFile {
  int resolution = 0;
  uint64_t seed = 0;
  float noise = 0.f;
  float band = 0.07f;
  std::vector<TrainingPatch> patches;
};

// Writes to path + ".tmp" and renames, so a stopped run never leaves a half file under the
// final name. Throws nvd::Error on a patch with the wrong sizes or an I/O failure.
void writePatchFile(const std::string& path, const PatchFile& file);
// Throws nvd::Error naming the file: bad magic, other version or edge, truncation, size
// mismatch, checksum mismatch, non-finite feature.
PatchFile readPatchFile(const std::string& path);

// IEEE 754 binary16 with round-to-nearest-even (overflow to infinity).
uint16_t floatToHalf(float value);
float halfToFloat(uint16_t half);

}  // namespace nvd::train
