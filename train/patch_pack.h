#pragma once
// A training pack (`.nvdz`): the patches of many parts in a file small enough to carry to a
// machine that cannot build them (no OpenCASCADE for the parts and their ground truth). A
// `.nvdp` patch is 270 KB, about 2.4x less under zlib, because its fp16 features are mostly
// noise-like low bits; but the features follow from the part's bare scan alone
// (train/patch_features.h), so a pack stores per part the scan (10,000 float32 points),
// the patch origins and the ground-truth flags, and nvd-unpack computes the features and the
// analytic flags again: about 80 KB per part of 8 patches instead of 2.2 MB.
//
// File layout (little-endian): 16-byte header "NVDPACK1", u32 version = 1, u32 zero; then
// records, each: u32 "NVDR", u32 compressed size, u32 raw size, u64 FNV-1a 64 of the compressed
// bytes, the zlib stream of the raw record:
//   u64 seed, u8 split (0 train, 1 validation), 3 zero bytes, u32 resolution, f32 noise,
//   f32 band, u32 point count n, u32 patch count m, u64 feature checksum (FNV-1a 64 of the fp16
//   features of the m patches as `.nvdp` stores them: whether a rebuilt file equals the
//   original), the 3n float32 coordinates byte-planed (byte b of every value, b = 0..3: the
//   sign and exponent bytes compress, the mantissa bytes do not), then per patch i32 origin[3]
//   and the bit-packed boundary flags (train/patch_file.h's bit order).
// Records are appended whole, so a stopped writer leaves complete records and at most a torn
// tail, which the next writer cuts off.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "train/patch_file.h"

namespace nvd::train {

struct PackedPart {
  uint64_t seed = 0;
  bool validation = false;
  int resolution = 256;
  float noise = 0.f;
  float band = 0.07f;
  std::vector<Vec3f> points;  // the bare scan in the canonical frame
  std::vector<std::array<int32_t, 3>> origins;
  std::vector<std::vector<uint8_t>> boundary;  // per patch kPatchVoxelCount 0/1 flags
  uint64_t feature_checksum = 0;
};

// The part of `file`, whose features were computed from `points` (train/build_patches.h).
PackedPart packedPartOf(const PatchFile& file, const std::vector<Vec3f>& points, bool validation);
// FNV-1a 64 of the patches' features as fp16, in patch order.
uint64_t featureChecksum(const PatchFile& file);

// The patch file of a packed part: the features and the analytic flags computed from its
// points (train/patch_features.h). Throws nvd::Error on an inconsistent part.
PatchFile unpackPart(const PackedPart& part);

// Appends records to a pack; an existing pack's complete records are kept (and their seeds
// reported by seeds()), a torn tail is cut off. Throws nvd::Error naming the file.
class PackWriter {
 public:
  explicit PackWriter(std::string path);
  const std::vector<uint64_t>& seeds(bool validation) const { return validation ? val_seeds_ : train_seeds_; }
  uint64_t bytes() const { return bytes_; }
  // The record of `part`, compressed (what append writes).
  static std::vector<uint8_t> encode(const PackedPart& part);
  void append(const std::vector<uint8_t>& record, const PackedPart& part);

 private:
  std::string path_;
  uint64_t bytes_ = 0;
  std::vector<uint64_t> train_seeds_, val_seeds_;
};

// The compressed records of a pack, in file order. Throws nvd::Error naming the file on a bad
// header or a torn or corrupt record.
std::vector<std::vector<uint8_t>> readPackRecords(const std::string& path);
// One record of readPackRecords. Throws nvd::Error naming `context` when it does not decode.
PackedPart decodePackRecord(const std::vector<uint8_t>& record, const std::string& context);

}  // namespace nvd::train
