#pragma once
// A fitted curve, in canonical coordinates, with OpenCASCADE's parametrisations. With
// X = x_direction, N = direction (the plane normal for conics), Y = N x X:
//   line     C(t) = L + t D                               (D = direction, unit)
//   circle   C(t) = L + r (cos t X + sin t Y)             (L: the centre)
//   ellipse  C(t) = L + a cos t X + b sin t Y             (a = radius >= b = minor_radius)
//   other    a polyline through `samples` (a general surface-surface intersection),
//            t = the sample index (fractional between samples)
// [first, last] is the trimmed range of t; a closed conic has last - first = 2 pi.
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry.h"
#include "core/primitive_types.h"

namespace nvd::fit {

struct Curve {
  CurveType type = CurveType::Line;
  Vec3d location = Vec3d::Zero();
  Vec3d direction = Vec3d::UnitZ();     // unit: the line's direction, or the conic's normal
  Vec3d x_direction = Vec3d::UnitX();   // unit, perpendicular to direction (conics)
  double radius = 0.0;                  // circle; ellipse: major semi-axis
  double minor_radius = 0.0;            // ellipse: minor semi-axis
  double first = 0.0, last = 0.0;
  std::vector<Vec3d> samples;           // Other only

  Vec3d yDirection() const { return direction.cross(x_direction); }
  bool closed() const;                  // a conic whose trim covers the whole period
};

double curveDistance(const Curve& c, const Vec3d& p);  // to the untrimmed curve
// Parameter of the curve point closest to p: a line's t in R; a conic's t in [0, 2 pi);
// Other: fractional sample index.
double curveParameter(const Curve& c, const Vec3d& p);
Vec3d curvePoint(const Curve& c, double t);
// Length of the trimmed curve [first, last].
double curveLength(const Curve& c);

}  // namespace nvd::fit
