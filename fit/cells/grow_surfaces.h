#pragma once
// Surfaces grow from their cells into the boundary layer up to their neighbours (reference
// notes 5.6, "restricted" growth): breadth-first over 26-neighbours, all surfaces in
// lockstep layers. A claimable node u next to a node of surface s joins s when its projected
// point is within `accept` of s and within `max_step` of the neighbour's projected point (no
// jumping across a gap to another sheet of the same surface); a node several surfaces reach
// in the same layer goes to the closest. Why: the cells stop a few voxels short of every
// edge; grown surfaces meet there, and where they meet is their common boundary.
#include <cstdint>
#include <vector>

#include "core/grid.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

struct GrowthOptions {
  double accept = 0.004;
  double max_step = 0.03;
  int max_layers = 16;
};

// owner: per grid node, the surface index or -1 (updated in place); claimable: nodes that
// may change from -1 to a surface.
void growSurfaces(const UdfGrid& udf, const std::vector<Surface>& surfaces, std::vector<int32_t>& owner,
                  const std::vector<uint8_t>& claimable, const GrowthOptions& options);

}  // namespace nvd::fit
