#pragma once
// Least-squares plane of a point set, and two helpers the other surface fitters' initial
// guesses share: an even subsample and PCA normals from k nearest neighbours (for inputs
// that carry no normals).
#include <optional>
#include <vector>

#include "fit/primitives/fit_points.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// The plane through the centroid whose normal (axis) is the direction of least spread,
// x_direction that of most spread, location the centroid. nullopt for fewer than 3 points,
// coincident or collinear points, or non-finite input. Normals are not used.
std::optional<Surface> fitPlane(const FitPoints& input);

// Indices 0..count-1 thinned to at most max_count by an even stride (all of them when
// count <= max_count); deterministic.
std::vector<size_t> strideSubsample(size_t count, size_t max_count);

// A unit normal (arbitrary sign) at each query point: the direction of least spread of its
// `neighbours` nearest points of `cloud` (kd-tree search). A query with fewer than 3
// distinct neighbours gets a zero vector.
std::vector<Vec3d> estimatePcaNormals(const std::vector<Vec3d>& cloud, const std::vector<Vec3d>& queries,
                                      int neighbours);

}  // namespace nvd::fit
