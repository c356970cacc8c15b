#pragma once
// The UDF's far region flooded from labelled seeds, deepest first (a marker watershed on d).
// Every far node is reached along the path from a seed whose shallowest node is deepest (a
// maximin path); it takes that seed's label and that shallowest depth, its "pass". Flooded from
// the grid's border alone, open space has a pass equal to its own depth (it drains outward,
// d growing), while a region that reaches the border only through a narrow neck has a pass
// well below its depth: the neck's depth. In a sampled surface such a neck is a gap between
// the points that the band does not cover (fit/brep/solid_occupancy.h).
#include <cstdint>
#include <utility>
#include <vector>

#include "core/grid.h"

namespace nvd::fit {

struct DepthFlood {
  double level = 0;            // canonical units per depth level
  std::vector<uint16_t> pass;  // per node, in levels (1 + floor(d / level) for the node itself); 0: not reached
  std::vector<int8_t> label;   // per node, the label of the seed that reached it; 0: not reached
  uint16_t levelOf(float d) const;
};

// Floods the nodes with d > far (channel 0 of udf) from `seeds` (node, nonzero label; seeds
// that are not far are ignored), 6-connected, the deepest pass first. Depths are quantized to
// `level` (canonical units); ties at one level go to whichever seed's flood came last.
DepthFlood floodByDepth(const UdfGrid& udf, float far, const std::vector<std::pair<size_t, int8_t>>& seeds,
                        double level);

}  // namespace nvd::fit
