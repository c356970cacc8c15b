#pragma once
// A fitted surface: one of the five analytic types, in canonical coordinates, with
// OpenCASCADE's parametrisations (so trims in (u, v) carry over to OCC faces unchanged).
// With X = x_direction, Z = axis, Y = Z x X (a right-handed unit frame):
//   plane     P(u,v) = L + u X + v Y                                   (L: a point on it)
//   cylinder  P(u,v) = L + r (cos u X + sin u Y) + v Z                 (L: on the axis)
//   cone      P(u,v) = L + v sin(a) (cos u X + sin u Y) + v cos(a) Z   (L: the apex, a: semi-angle,
//                      v >= 0 is the nappe that opens along +Z; OCC's gp_Cone with reference
//                      radius 0 at the apex)
//   sphere    P(u,v) = L + r cos v (cos u X + sin u Y) + r sin v Z     (L: the centre)
//   torus     P(u,v) = L + (R + r cos v)(cos u X + sin u Y) + r sin v Z (L: the centre, R = radius,
//                      r = minor_radius)
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry.h"
#include "core/primitive_types.h"

namespace nvd::fit {

struct Surface {
  SurfaceType type = SurfaceType::Plane;
  Vec3d location = Vec3d::Zero();
  Vec3d axis = Vec3d::UnitZ();         // unit; plane: the normal
  Vec3d x_direction = Vec3d::UnitX();  // unit, perpendicular to axis
  double radius = 0.0;                 // cylinder, sphere; torus: major radius
  double minor_radius = 0.0;           // torus
  double semi_angle = 0.0;             // cone, radians in (0, pi/2)

  Vec3d yDirection() const { return axis.cross(x_direction); }
};

// Unsigned Euclidean distance from p to the (untrimmed) surface. Cone: to its one nappe,
// so a point behind the apex is at its distance from the apex.
double surfaceDistance(const Surface& s, const Vec3d& p);
// The closest point of the surface to p (for a point on the axis of a cylinder, sphere
// centre etc., any of the equally close points).
Vec3d closestSurfacePoint(const Surface& s, const Vec3d& p);
// Unit normal at the surface point closest to p (sign: the parametrisation's dP/du x dP/dv;
// a plane's normal is its axis).
Vec3d surfaceNormal(const Surface& s, const Vec3d& p);
// (u, v) of the surface point closest to p; u in [0, 2 pi) for the periodic directions.
Eigen::Vector2d surfaceParameters(const Surface& s, const Vec3d& p);
Vec3d surfacePoint(const Surface& s, double u, double v);
// Signed side of p with respect to s: > 0 on the side the surface normal points to (plane:
// along its axis; cylinder, cone, sphere, torus: outside), < 0 on the other, ~distance.
double surfaceSide(const Surface& s, const Vec3d& p);

// x_direction made perpendicular to axis (any perpendicular when it is parallel), both unit.
void orthonormalizeFrame(Surface& s);

}  // namespace nvd::fit
