#pragma once
// Cell mask preparation and hole filling along the direction field (reference notes 5.2).
//
// markBandAndBorder: boundary |= (d > band) | (within `border` voxels of the grid edge), as
// the authors' mark_boundary does; the result's zeros are the candidate cell voxels.
//
// fillHolesAlongRays: one pass over every band voxel v: march +-g(v) voxel by voxel, collect
// the voxels while d <= band, |d - d_prev| <= max_change_voxels voxels and g stays parallel
// to g(v) (cos >= direction_cos; one surface crossing per direction is allowed where
// cos < crossing_cos and d < 1 voxel, after which the test expects anti-parallel g). If
// strictly more than half of v and its collected voxels are boundary, all become boundary.
// Differences from the authors' dilate_along_the_ray: the crossing sign is reset for each
// direction (theirs leaks from the first direction into the second, so after a crossing
// the second direction collects nothing); the step is one voxel of this grid (2/(R-1), not
// 2/256); the crossing test is symmetric to the parallel test (cos < -0.9 instead of
// -0.99) so noisy point-cloud directions still cross; each direction is capped at
// max_steps steps. Flags are read from the input and written to a copy (one pass, as theirs).
#include "core/grid.h"

namespace nvd::gpu {
class Context;
}

namespace nvd::grid {

struct HoleFillingOptions {
  float band = 0.07f;
  float direction_cos = 0.9f;
  float crossing_cos = -0.9f;
  float max_change_voxels = 4.f;
  int max_steps = 32;  // per direction; fixed in the shader
};

BoundaryMask markBandAndBorder(const UdfGrid& udf, const BoundaryMask& boundary, float band = 0.07f, int border = 2);

BoundaryMask fillHolesAlongRays(gpu::Context& context, const UdfGrid& udf, const BoundaryMask& boundary,
                                const HoleFillingOptions& options = {});
BoundaryMask fillHolesAlongRaysReference(const UdfGrid& udf, const BoundaryMask& boundary,
                                         const HoleFillingOptions& options = {});

}  // namespace nvd::grid
