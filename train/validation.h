#pragma once
// The validation figures of a fit and of `nvd-train evaluate`: over every patch of a folder,
// in eval mode, inside the band (d <= the file's band), with boundary = probability > 0.5
// (strict, as the inference driver decides): the network's precision/recall/F1, the analytic
// rule's, the F1 of flagging every band voxel (the trivial baseline), and the band focal loss.
#include <cstdint>
#include <string>

#include "train/patch_store.h"
#include "train/torch_unet.h"

namespace nvd::train {

constexpr float kBoundaryThreshold = 0.5f;

struct BoundaryCounts {
  int64_t true_positives = 0, false_positives = 0, false_negatives = 0;
  double precision() const;  // 0 when nothing is flagged
  double recall() const;     // 0 when there is no boundary
  double f1() const;         // 2 TP / (2 TP + FP + FN), 0 when both are empty
};

struct ValidationReport {
  int64_t patches = 0;
  int64_t band_voxels = 0;
  int64_t band_boundary = 0;  // ground-truth boundary voxels in the band
  BoundaryCounts network, analytic;
  double loss = 0.0;  // focal loss summed over all band voxels / band_voxels
  // Flagging every band voxel: precision = boundary share, recall = 1.
  double allBoundaryF1() const;
};

// Runs `model` in eval mode (and restores its mode) over every patch read so far by `folder`,
// `batch` patches at a time, without gradients. `distance_scale` multiplies the d channel the
// network is given (the band and the figures keep the stored d): at resolution R with a
// network trained at R0, R0/R makes it see distances in voxel units of its training grid,
// the alternative to the canonical frame that weights/FORMAT.md's "Distances" measures.
ValidationReport validate(UNet3D& model, const PatchFolder& folder, int batch, float distance_scale = 1.f);

// One line for the terminal, e.g. "val loss 0.0121 | net P 0.81 R 0.74 F1 0.77 | ...".
std::string describeValidation(const ValidationReport& report);
std::string validationCsvHeader();
std::string validationCsvRow(int64_t step, const ValidationReport& report);

}  // namespace nvd::train
