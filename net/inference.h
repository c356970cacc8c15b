#pragma once
// Whole-grid boundary prediction, as the authors' test_model.py does it:
// 32^3 patches at stride 16 over the R^3 UDF grid (patch origins 0, 16, ..., R-32 per axis);
// each patch contributes only its central 16^3 [8, 24), so together the centres tile voxels
// 8 .. R-9 exactly once. The outer 8-voxel shell is marked boundary (mask 1, probability 1),
// as the reference pads with 1. Optional 4-pass flip TTA: identity, then for axis a in x,y,z
// flip that spatial axis and negate g_a, run, flip the prediction back; the four sigmoid
// probabilities are averaged. boundary = probability > threshold (strict).
//
// Band skipping (our addition, the reference runs every patch): a patch whose central 16^3
// holds no voxel with d <= band is not run; its centre is marked 0 (not boundary,
// probability 0), which is safe because later stages only look at band voxels.
#include <cstdint>

#include "core/grid.h"
#include "net/backend.h"

namespace nvd::net {

struct InferenceOptions {
  int batch_size = 16;          // patches per backend call (capped by maxBatch())
  bool flip_tta = true;         // the authors' 4-pass flip test-time augmentation
  float threshold = 0.5f;       // boundary = mean probability > threshold
  float band = 0.07f;           // skip patches with no centre voxel at d <= band; < 0 runs all
  bool keep_probabilities = false;
};

struct InferenceStats {
  int64_t patches_total = 0;
  int64_t patches_run = 0;
  int64_t patches_skipped = 0;
  int64_t network_patch_evaluations = 0;  // patches_run x passes
  int64_t boundary_voxels = 0;            // mask ones, shell included
  double seconds_total = 0.0;
  double seconds_network = 0.0;           // inside backend.forward
};

struct InferenceResult {
  BoundaryMask mask;         // R^3, 1 = boundary
  Grid3<float> probability;  // R^3 when keep_probabilities, else empty
  InferenceStats stats;
};

// udf: 4 channels (d, gx, gy, gz); R must be a multiple of 16 and >= 32. Throws nvd::Error
// on a grid or backend that does not fit.
InferenceResult predictBoundary(const UdfGrid& udf, UNetBackend& backend,
                                const InferenceOptions& options = {});

// Patch origins along one axis for resolution R (0, 16, ..., R-32).
int patchesPerAxis(int resolution);

// Whether the patches tile an R^3 grid: R a multiple of 16 and >= 32 (predictBoundary's rule).
bool patchesTileResolution(int resolution);

}  // namespace nvd::net
