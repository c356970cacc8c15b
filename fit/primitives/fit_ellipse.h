#pragma once
// Ellipse in space through 3-D points.
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/curve.h"

namespace nvd::fit {

// The ellipse minimising the sum of squared Euclidean distances from the points to it, with
// radius >= minor_radius and x_direction the major axis; nullopt for fewer than 8 points,
// coincident or collinear points, a best conic that is not an ellipse, or semi-axes that are
// not finite, not positive or above 100 (canonical units). Untrimmed (first = last = 0).
// A near-circular input gives radius ~= minor_radius with an arbitrary major axis.
std::optional<Curve> fitEllipse(const std::vector<Vec3d>& points);

}  // namespace nvd::fit
