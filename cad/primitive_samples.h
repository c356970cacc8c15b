#pragma once
// Points sampled on ground-truth primitives, each tagged with its per-category index
// (surface index for surface samples, curve index for curve samples).
#include <vector>

#include "core/geometry.h"

namespace nvd::cad {

struct PrimitiveSamples {
  std::vector<Vec3d> points;
  std::vector<Vec3d> normals;   // outward surface normals (surfaces), unit tangents (curves)
  std::vector<int> primitive;
  size_t size() const { return points.size(); }
};

}  // namespace nvd::cad
