#pragma once
// Inside/outside of the part on the grid, from the unsigned distance field alone.
// The UDF says how far a node is from the surface but not on which side. Away from the
// surface the side is topological: the region {d > far} splits into connected components;
// those that reach the grid border are outside (the part sits well inside [-1,1]^3), the
// enclosed ones are inside the material. Nodes with d <= far (the band, where the UDF's
// noise and the unknown wall thickness make the side uncertain) stay unknown. Thin walls
// (thinner than 2 far) have no inside node at all: a signed term from oriented points
// (buildSolid's point votes) has to cover them.
#include <cstdint>

#include "core/grid.h"

namespace nvd::fit {

enum Occupancy : int8_t { kOutside = -1, kUnknown = 0, kInside = 1 };

struct OccupancyOptions {
  double far_voxels = 2.5;  // d > far_voxels * grid spacing is "away from the surface"
};

// -1 outside, +1 inside, 0 unknown, one channel, the UDF's resolution. Reads channel 0 (d).
Grid3<int8_t> solidOccupancy(const UdfGrid& udf, const OccupancyOptions& options = {});

struct OccupancyCounts {
  size_t inside = 0, outside = 0, unknown = 0;
};
OccupancyCounts countOccupancy(const Grid3<int8_t>& occupancy);

}  // namespace nvd::fit
