#pragma once
// The points every fit uses: a band node p moved onto the surface by its UDF, q = p + d g
// (reference notes 5.1), with g as its (unsigned) normal. Nodes on both sides of a thin
// surface land on the same spot, so each set is thinned on a grid a quarter of a voxel wide
// (one point per occupied grid cell, the first in node order), which keeps the fit weights
// even without losing resolution.
#include <cstdint>
#include <vector>

#include "core/grid.h"
#include "fit/primitives/fit_points.h"

namespace nvd::fit {

inline Vec3d projectedPoint(const UdfGrid& udf, size_t node) {
  const int R = udf.resolution;
  const int i = int(node / (size_t(R) * R)), j = int((node / R) % R), k = int(node % R);
  const float* v = &udf.data[4 * node];
  return udf.position(i, j, k) + double(v[0]) * Vec3d(v[1], v[2], v[3]);
}

inline Vec3d projectedNormal(const UdfGrid& udf, size_t node) {
  const float* v = &udf.data[4 * node];
  const Vec3d g(v[1], v[2], v[3]);
  const double n = g.norm();
  return n > 0 ? Vec3d(g / n) : Vec3d::UnitZ();
}

// Projected points and normals of `nodes`, thinned (cell = thin_cell canonical units; 0: no
// thinning). `kept` (optional) receives the node of each kept point.
FitPoints projectedPoints(const UdfGrid& udf, const std::vector<size_t>& nodes, double thin_cell,
                          std::vector<size_t>* kept = nullptr);

}  // namespace nvd::fit
