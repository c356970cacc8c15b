#include "cad/same_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

namespace nvd::cad {
namespace {

bool sameLength(double a, double b) { return std::abs(a - b) <= kSameGeometryDistance; }
bool samePoint(const Vec3d& a, const Vec3d& b) { return (a - b).norm() <= kSameGeometryDistance; }

// Unit directions equal up to sign: |a x b| = sin of the angle between the two lines.
bool parallel(const Vec3d& a, const Vec3d& b) {
  return a.normalized().cross(b.normalized()).norm() <= kSameGeometryAngle;
}

// The line through `point` along `direction` holds `other` (within the distance).
bool onLine(const Vec3d& point, const Vec3d& direction, const Vec3d& other) {
  return direction.normalized().cross(other - point).norm() <= kSameGeometryDistance;
}

bool sameAxisLine(const Vec3d& pa, const Vec3d& da, const Vec3d& pb, const Vec3d& db) {
  return parallel(da, db) && onLine(pa, da, pb);
}

}  // namespace

bool onSameSurface(const GtSurface& a, const GtSurface& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case SurfaceType::Plane:  // same normal line direction, same offset along it
      return parallel(a.axis, b.axis) && std::abs(a.axis.normalized().dot(b.location - a.location)) <= kSameGeometryDistance;
    case SurfaceType::Cylinder:
      return sameAxisLine(a.location, a.axis, b.location, b.axis) && sameLength(a.radius, b.radius);
    case SurfaceType::Cone:  // the apex and the half-angle fix the cone, whatever the reference circle
      return parallel(a.axis, b.axis) && samePoint(a.apex, b.apex) &&
             std::abs(std::abs(a.semi_angle) - std::abs(b.semi_angle)) <= kSameGeometryAngle;
    case SurfaceType::Sphere:
      return samePoint(a.location, b.location) && sameLength(a.radius, b.radius);
    case SurfaceType::Torus:
      return samePoint(a.location, b.location) && parallel(a.axis, b.axis) && sameLength(a.radius, b.radius) &&
             sameLength(a.minor_radius, b.minor_radius);
    case SurfaceType::Other:
      return false;
  }
  return false;
}

bool onSameCurve(const GtCurve& a, const GtCurve& b) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case CurveType::Line:
      return sameAxisLine(a.location, a.direction, b.location, b.direction);
    case CurveType::Circle:
      return samePoint(a.location, b.location) && parallel(a.direction, b.direction) && sameLength(a.radius, b.radius);
    case CurveType::Ellipse:
      return samePoint(a.location, b.location) && parallel(a.direction, b.direction) &&
             parallel(a.x_direction, b.x_direction) && sameLength(a.radius, b.radius) &&
             sameLength(a.minor_radius, b.minor_radius);
    case CurveType::Other:
      return false;
  }
  return false;
}

}  // namespace nvd::cad
