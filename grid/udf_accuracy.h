#pragma once
// Accuracy of a UDF grid against an analytic shape: |d - d_exact| in voxel units and the
// angle between g and the exact direction, over the nodes inside the band (d_exact <= band)
// and, separately, over the nodes outside it.
#include <cstddef>

#include "core/grid.h"
#include "grid/analytic_shapes.h"

namespace nvd::grid {

struct UdfErrorStats {
  size_t nodes = 0;
  double median_voxels = 0, p95_voxels = 0, max_voxels = 0;
  double median_angle_degrees = 0, p95_angle_degrees = 0;
};

struct UdfAccuracy {
  UdfErrorStats band;  // d_exact <= band
  UdfErrorStats far;   // d_exact > band
};

UdfAccuracy measureUdfAccuracy(const UdfGrid& udf, const AnalyticShape& shape, double band = 0.07);

}  // namespace nvd::grid
