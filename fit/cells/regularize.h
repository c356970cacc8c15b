#pragma once
// CAD parts are made of aligned features: the holes of a flange share one axis direction
// with its faces' normals, a cylinder cut by a face perpendicular to it meets it in a circle.
// Fits from sampled data miss that by a fraction of a degree, which turns every such circle
// into a slightly elliptic intersection. Two regularisations undo it:
//  - snapAxes: directions (plane normals; cylinder, cone and torus axes) closer than
//    `max_degrees` to an already accepted direction (sign-free, largest support first) take
//    it; planes keep their centroid, cylinders refit centre and radius with the axis fixed,
//    cones and tori rotate about their location. A snap that raises a surface's mean error
//    by more than half, plus `allowance`, is undone (the allowance matters on exact samples,
//    whose errors are so small that a snap by 1e-4 rad more than doubles them).
//  - snapNearCircle: an ellipse whose semi-axes differ by less than `relative` becomes the
//    circle of their mean radius.
#include <vector>

#include "fit/primitives/curve.h"
#include "fit/primitives/fit_points.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// The allowance (voxels) with which the reconstruction and the completion snap axes.
constexpr double kSnapAllowanceVoxels = 0.05;

// supports[i]: the points surface i was fitted on (for the refits and the error check).
// Returns how many surfaces changed direction.
int snapAxes(std::vector<Surface>& surfaces, const std::vector<FitPoints>& supports, double allowance,
             double max_degrees = 2.0);

void snapNearCircle(Curve& c, double relative = 0.01);

}  // namespace nvd::fit
