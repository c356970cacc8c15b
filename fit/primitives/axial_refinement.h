#pragma once
// What the Levenberg-Marquardt refinements of the surfaces about an axis (cylinder, cone,
// torus) share: the axis as unconstrained parameters, a point's coordinates about it, and
// the run itself scored by its mean squared residual.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/geometry.h"
#include "fit/primitives/levenberg_marquardt.h"

namespace nvd::fit {

// An axis line near a start (unit axis z0 through point0) as four parameters: two tilts of
// z0 along its perpendicular frame (x0, y0), renormalised, so the unit length needs no
// constraint, and two offsets of the point across z0 (sliding along the axis changes no
// line). All zero is the start; the frame is fixed, so the map is smooth for the LM's
// finite differences.
struct TiltedAxis {
  Vec3d z0, x0, y0, point0;

  TiltedAxis(const Vec3d& axis, const Vec3d& point)
      : z0(axis.normalized()), x0(z0.unitOrthogonal()), y0(z0.cross(x0)), point0(point) {}
  // params[0], params[1]: the tilts.
  Vec3d axis(const Eigen::VectorXd& params) const { return (z0 + params[0] * x0 + params[1] * y0).normalized(); }
  // params[2], params[3]: the offsets.
  Vec3d point(const Eigen::VectorXd& params) const { return point0 + params[2] * x0 + params[3] * y0; }
};

// Height along a unit axis and distance from it of the offset d = p - (a point on the axis);
// max(0, .) because rounding can make |d|^2 - h^2 slightly negative on the axis.
struct AxialCoordinates {
  double height, radial;
};
inline AxialCoordinates axialCoordinates(const Vec3d& d, const Vec3d& axis) {
  const double h = axis.dot(d);
  return {h, std::sqrt(std::max(0.0, d.squaredNorm() - h * h))};
}

// Levenberg-Marquardt from `params` with the refinements' relative tolerance 1e-9; the mean
// squared residual over `residual_count`, or infinity (`params` then meaningless) when the
// parameters or the cost are no longer finite.
double refineMeanSquared(const ResidualFunction& residuals, Eigen::VectorXd& params, size_t residual_count,
                         int max_iterations);

}  // namespace nvd::fit
