#pragma once
// Cylinder fit: axis from the normals and/or a search over directions, then geometric
// Levenberg-Marquardt. Also the 2-D algebraic circle fit the cylinder and torus
// initialisations share.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "fit/primitives/fit_points.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// location = the axis point closest to the points' centroid, axis, radius; x_direction
// points away from the centroid (the patch lies around u = pi, away from the u seam).
// nullopt for fewer than 8 points, degenerate (coincident/collinear) points, or a radius
// that is non-finite or > 100. Normals (any sign) help but are optional.
std::optional<Surface> fitCylinder(const FitPoints& input);

struct PlanarCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0;
  double rms_distance = 0;  // root mean square of the points' distances to the circle
};
// Algebraic (Kasa) circle through 2-D points: minimises sum (|q - c|^2 - r^2)^2, a linear
// solve. nullopt for fewer than 3 points, (near-)collinear points with a radius beyond
// max_radius, or a degenerate system.
std::optional<PlanarCircle> fitPlanarCircleAlgebraic(const std::vector<Eigen::Vector2d>& points,
                                                     double max_radius = 1e6);

}  // namespace nvd::fit
