#pragma once
// Cone fit: apex and axis from the tangent planes (given or PCA-estimated normals), the
// semi-angle from the points' meridian line, then geometric Levenberg-Marquardt.
#include <optional>

#include "fit/primitives/fit_points.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// location = apex, axis opening towards the points (the fitted nappe is v >= 0),
// semi_angle in [1, 89] degrees, x_direction pointing away from the points' centroid (the
// patch lies around u = pi). nullopt for fewer than 10 points, degenerate points, a fit
// that fails, a semi-angle outside [1, 89] degrees (the caller prefers a cylinder or a
// plane there) or an apex farther than 100 from the origin. Normals (any sign) are
// estimated from the points when absent.
std::optional<Surface> fitCone(const FitPoints& input);

}  // namespace nvd::fit
