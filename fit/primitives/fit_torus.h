#pragma once
// Torus fit: the axis as the line meeting all normal lines, the meridian circle in (rho, h),
// then geometric Levenberg-Marquardt. For ring tori and for the partial patches of CAD
// fillets (a quarter tube along a rounded edge).
#include <optional>

#include "fit/primitives/fit_points.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// location = centre, axis, radius = major R, minor_radius = r (both > 0; R < r, a spindle
// torus, is allowed), x_direction pointing away from the points' centroid (the patch lies
// around u = pi). nullopt for fewer than 10 points, degenerate points, a failed fit, or a
// radius/centre beyond 100. Normals (any sign) are estimated from the points when absent.
std::optional<Surface> fitTorus(const FitPoints& input);

}  // namespace nvd::fit
