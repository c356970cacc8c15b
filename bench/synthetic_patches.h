#pragma once
// Deterministic UDF-like network inputs for benchmarks: each patch is the unsigned distance
// field (d, g) of two simple surfaces (sphere, box, cylinder, plane pairs) sampled on 32^3
// nodes at the spacing of a 256^3 grid, so the net sees the kind of input it was trained on
// (smooth distance, unit foot directions, Voronoi seams between the surfaces), not noise.
#include <vector>

#include "core/grid.h"

namespace nvd::bench {

// count x 4 x 32^3 floats, NCDHW (channels d, gx, gy, gz; g points to the closest surface point).
std::vector<float> syntheticUdfPatches(int count);

// A whole R^3 UDF grid (core/grid.h layout, 4 channels) of a small "part": an axis-aligned
// box surface [-0.5,0.5]x[-0.35,0.35]x[-0.25,0.25] plus a cylinder surface (radius 0.15,
// axis z through (0.5, 0, 0)) and a sphere surface (radius 0.2 at (-0.45, 0.2, 0.1)).
UdfGrid syntheticUdfGrid(int resolution);

}  // namespace nvd::bench
