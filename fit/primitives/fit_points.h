#pragma once
// What a fitter gets: points in canonical coordinates and, optionally, one unit normal per
// point whose sign is arbitrary (the projected voxels of a cell carry the direction field g,
// which flips across the surface; an input cloud may have none).
#include <vector>

#include "core/geometry.h"

namespace nvd::fit {

struct FitPoints {
  std::vector<Vec3d> points;
  std::vector<Vec3d> normals;  // empty, or one per point
  bool hasNormals() const { return !normals.empty() && normals.size() == points.size(); }
  size_t size() const { return points.size(); }
};

}  // namespace nvd::fit
