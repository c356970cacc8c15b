#pragma once
// A small learnable stand-in for `nvd dataset` output, for tests, smoke runs and timing
// (`nvd-train toy-data`): each patch is cut by a few random planes; the features are the exact
// distance and unit direction to the nearest plane, and the boundary is the Voronoi rule of
// the real labels (a voxel is boundary when one of its 26 neighbours has another nearest
// plane). So the boundary sits where the direction field jumps, which a small U-Net learns
// within a few dozen steps. Deterministic for a seed on every platform (our own generator).
#include <cstdint>
#include <string>

#include "train/patch_file.h"

namespace nvd::train {

constexpr int kToyResolution = 128;  // the grid the voxel size is taken from
constexpr float kToyBand = 0.07f;

PatchFile toyPatchFile(uint64_t seed, int patch_count);

// DIR/train/toy_<n>.nvdp and DIR/val/toy_<n>.nvdp (folders created as needed).
void writeToyDataset(const std::string& dir, int train_files, int val_files, int patches_per_file, uint64_t seed);

}  // namespace nvd::train
