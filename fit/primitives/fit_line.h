#pragma once
// Least-squares line through 3-D points.
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/curve.h"

namespace nvd::fit {

// The line minimising the sum of squared orthogonal distances; nullopt for fewer than 3
// points, coincident points or non-finite input. Untrimmed (first = last = 0).
std::optional<Curve> fitLine(const std::vector<Vec3d>& points);

}  // namespace nvd::fit
