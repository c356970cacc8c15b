#pragma once
// Samples of a fitted surface inside its trim, at `density` points per unit area (the
// evaluation layout uses the ground truth's 10000). The trim is the region of the surface
// within `reach` of its support points (the projected nodes of its cells and of its growth
// up to the neighbours). The parameter box of the support is cut into cells about a fifth
// of the sample spacing wide in space; each cell gets one uniform point, kept with
// probability area(cell) x density, which is area-uniform for every parametrisation
// (the area element |dP/du x dP/dv| is analytic per type).
// The support stops within a voxel of the surface's edges but not exactly there, so the
// samples are also clipped by the surface's trimmed curves: a sample whose closest curve
// point c (inside the curve's trim) is within `reach` keeps only the side of the curve the
// support lies on, i.e. sign(b.(p - c)) = sign(b.(s - c)) with b = n x t the in-surface
// direction across the curve at c and s the mean of the support points near c.
#include <cstdint>
#include <vector>

#include "fit/primitives/curve.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

std::vector<Vec3d> sampleTrimmedSurface(const Surface& s, const std::vector<Vec3d>& support,
                                        const std::vector<const Curve*>& curves, double reach, double density,
                                        uint64_t seed);

}  // namespace nvd::fit
