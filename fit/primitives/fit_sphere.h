#pragma once
// Sphere fit: algebraic linear least squares for the initial guess, then geometric
// Levenberg-Marquardt on the point-to-sphere distances.
#include <optional>

#include "fit/primitives/fit_points.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// location = centre, radius; axis and x_direction are chosen so that the points' centroid
// lies at u = pi, v = 0 (away from the poles and from the u seam). nullopt for fewer than
// 6 points, coplanar/collinear/coincident points, or a radius that is non-finite or > 100.
// Normals are not needed and not used.
std::optional<Surface> fitSphere(const FitPoints& input);

}  // namespace nvd::fit
