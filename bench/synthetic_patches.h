#pragma once
// Deterministic UDF-like network inputs for benchmarks: each patch is the unsigned distance
// field (d, g) of two simple surfaces (sphere, box, cylinder, plane pairs) sampled on 32^3
// nodes at the spacing of a 256^3 grid, so the net sees the kind of input it was trained on
// (smooth distance, unit foot directions, Voronoi seams between the surfaces), not noise.
#include <vector>

namespace nvd::bench {

// count x 4 x 32^3 floats, NCDHW (channels d, gx, gy, gz; g points to the closest surface point).
std::vector<float> syntheticUdfPatches(int count);

}  // namespace nvd::bench
