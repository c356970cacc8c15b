#pragma once
// Samples of a fitted surface inside its trim, at `density` points per unit area (the
// evaluation layout uses the ground truth's 10000). The trim is the region of the surface
// within `reach` of its support points (the projected nodes of its cells and of its growth
// up to the neighbours). The parameter box of the support is cut into cells about a fifth
// of the sample spacing wide in space; each cell gets one uniform point, kept with
// probability area(cell) x density, which is area-uniform for every parametrisation
// (the area element |dP/du x dP/dv| is analytic per type).
#include <cstdint>
#include <vector>

#include "fit/surface.h"

namespace nvd::fit {

std::vector<Vec3d> sampleTrimmedSurface(const Surface& s, const std::vector<Vec3d>& support, double reach,
                                        double density, uint64_t seed);

}  // namespace nvd::fit
