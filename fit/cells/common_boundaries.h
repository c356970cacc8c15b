#pragma once
// Where two grown surfaces meet: every pair of 26-neighbour nodes owned by different
// surfaces whose projected points are within `max_gap` of each other is a contact, and the
// midpoint of the two projected points is a point of their common boundary. FF comes from
// the contacts; the points trim the pair's curves. Why the gap: inside a wall thinner than
// twice the band, the nodes of its two faces meet at the wall's mid-surface, but their
// projected points lie a wall's thickness apart; faces that share an edge meet where their
// projected points come together.
#include <cstdint>
#include <vector>

#include "core/grid.h"

namespace nvd::fit {

struct CommonBoundary {
  int a = 0, b = 0;  // a < b
  int64_t contacts = 0;
  std::vector<Vec3d> points;
};

// Sorted by (a, b).
std::vector<CommonBoundary> commonBoundaries(const UdfGrid& udf, const std::vector<int32_t>& owner, double max_gap);

}  // namespace nvd::fit
