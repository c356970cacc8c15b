#pragma once
// The order in which a fit sees its training samples, and the augmentation of each: epochs
// over every patch of the train folder in a shuffled order, each sample with a random one of
// the 48 cube symmetries. Everything random comes from one generator whose state, with the
// current epoch's order and position, serializes to text, so a resumed fit draws exactly the
// samples an uninterrupted one would have.
//
// Each epoch starts by rescanning the folder (files keep arriving while `nvd dataset` runs).
// The epoch's order names files, not load positions, so it does not depend on when each file
// was first read.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "train/cube_symmetry.h"
#include "train/patch_store.h"

namespace nvd::train {

struct Sample {
  PatchRef patch;
  int symmetry = 0;  // CubeSymmetry::fromIndex
};

class EpochSampler {
 public:
  explicit EpochSampler(uint64_t seed);

  // The next sample. Starts a new epoch (rescan, shuffle) when the current one is used up;
  // throws nvd::Error when the folder holds no patch, or when the current epoch (restored
  // from a checkpoint) names a file the folder no longer has.
  Sample next(PatchFolder& folder);

  int64_t epoch() const { return epoch_; }  // epochs started so far

  std::string serialize() const;
  // Throws nvd::Error naming `context` when `text` is not a serialize() result.
  static EpochSampler deserialize(const std::string& text, const std::string& context);

 private:
  void startEpoch(PatchFolder& folder);
  uint64_t below(uint64_t bound);  // uniform in [0, bound)

  std::mt19937_64 rng_;
  int64_t epoch_ = 0;
  std::vector<std::string> file_names_;     // files of the current epoch's order
  std::vector<std::pair<int, int>> order_;  // (index into file_names_, patch in file)
  size_t cursor_ = 0;                       // next entry of order_
  std::vector<int> folder_index_;           // file_names_[i] -> PatchFolder index (lazy)
};

}  // namespace nvd::train
