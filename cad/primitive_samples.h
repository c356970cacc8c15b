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

// The parts' samples one after the other (per-face or per-edge samples into one set).
inline PrimitiveSamples concatenateSamples(const std::vector<PrimitiveSamples>& parts) {
  PrimitiveSamples all;
  for (const auto& f : parts) {
    all.points.insert(all.points.end(), f.points.begin(), f.points.end());
    all.normals.insert(all.normals.end(), f.normals.begin(), f.normals.end());
    all.primitive.insert(all.primitive.end(), f.primitive.begin(), f.primitive.end());
  }
  return all;
}

}  // namespace nvd::cad
