#pragma once
// Circle in space through 3-D points (full circles and partial arcs).
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/curve.h"

namespace nvd::fit {

// The circle minimising the sum of squared Euclidean distances from the points to it;
// nullopt for fewer than 5 points, coincident or collinear points, or a radius that is not
// finite, not positive or above 100 (canonical units). Untrimmed (first = last = 0).
std::optional<Curve> fitCircle(const std::vector<Vec3d>& points);

}  // namespace nvd::fit
