#pragma once
// The training side's view of a folder of `.nvdp` files (train/patch_file.h): every patch held
// in memory, the features kept as the files' fp16 (half the memory of float32; decoded per
// sample). `nvd dataset` keeps adding files while a fit runs, so the folder can be rescanned;
// files are only ever added, and a file is read once. Writers rename "X.nvdp.tmp" to "X.nvdp"
// when complete, so a half-written file is never matched.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "train/patch_file.h"

namespace nvd::train {

struct StoredPatch {
  std::vector<uint16_t> features;  // fp16, channel-major [4][32][32][32]: d, gx, gy, gz
  std::vector<uint8_t> boundary;   // 0/1 ground truth
  std::vector<uint8_t> analytic;   // 0/1 flags of the analytic rule
  float band = 0.f;                // the file's band: loss and metrics use voxels with d <= band
};

struct PatchRef {
  int file = 0;   // PatchFolder::fileIndex
  int patch = 0;  // index inside the file
};

class PatchFolder {
 public:
  // Throws nvd::Error when `folder` is not an existing directory.
  explicit PatchFolder(std::string folder);

  // Reads every *.nvdp file not read yet (in name order); returns how many were added. A file
  // that does not read is an nvd::Error naming it.
  int rescan();

  const std::string& folder() const { return folder_; }
  int fileCount() const { return int(files_.size()); }
  const std::string& fileName(int file) const { return files_[size_t(file)].name; }  // name inside the folder
  int fileIndex(const std::string& name) const;                                      // -1 when not read
  int patchCount(int file) const { return int(files_[size_t(file)].patches.size()); }
  int64_t totalPatches() const;
  // Every patch, ordered by file name then index in the file, whatever order files were read in.
  std::vector<PatchRef> allPatches() const;

  const StoredPatch& patch(PatchRef ref) const { return files_[size_t(ref.file)].patches[size_t(ref.patch)]; }
  // float32 channel-major features of one patch (4 * 32^3 values into `out`).
  void decodeFeatures(PatchRef ref, float* out) const;

 private:
  struct File {
    std::string name;
    std::vector<StoredPatch> patches;
  };
  std::string folder_;
  std::vector<File> files_;  // in the order read
  std::map<std::string, int> index_by_name_;
};

// 1 where channel 0 (d) is <= band, else 0; kPatchVoxelCount values.
void bandMask(const float* features, float band, float* mask);

}  // namespace nvd::train
