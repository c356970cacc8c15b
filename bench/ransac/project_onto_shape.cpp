// Closest points on the five untrimmed analytic surfaces. With u the unit axis and, for a
// point p, h = (p - o)·u its height along the axis and e the unit radial direction of
// (p - o) - h u:
//   plane     q = p - ((p - o)·n) n
//   cylinder  q = o + h u + R e
//   sphere    q = c + R (p - c)/|p - c|
//   cone      the generator through p is g = cos(θ) u + sin(θ) e from the apex a; q is the
//             foot of p on that half-line, q = a + max(0, (p - a)·g) g (the far nappe maps
//             to the apex, which CGAL's one-sided cone also treats as its closest point)
//   torus     tube centre m = c + R e; q = m + r (p - m)/|p - m|
// On an axis (e undefined) any perpendicular direction is as close as any other.
#include "bench/ransac/ransac_shape.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace nvd::ransac {

namespace {

Vec3d anyPerpendicular(const Vec3d& u) {
  const Vec3d trial = std::abs(u.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitY();
  return u.cross(trial).normalized();
}

// Unit radial direction of v around axis u (v with its axial part removed).
Vec3d radialDirection(const Vec3d& v, const Vec3d& u) {
  const Vec3d radial = v - v.dot(u) * u;
  const double length = radial.norm();
  return length > 1e-12 ? Vec3d(radial / length) : anyPerpendicular(u);
}

Vec3d directionOr(const Vec3d& v, const Vec3d& fallback) {
  const double length = v.norm();
  return length > 1e-12 ? Vec3d(v / length) : fallback;
}

}  // namespace

const char* shapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::Plane: return "plane";
    case ShapeType::Cylinder: return "cylinder";
    case ShapeType::Cone: return "cone";
    case ShapeType::Sphere: return "sphere";
    case ShapeType::Torus: return "torus";
  }
  return "unknown";
}

Vec3d projectOntoShape(const RansacShape& s, const Vec3d& p) {
  const Vec3d& u = s.axis;
  const Vec3d v = p - s.location;
  switch (s.type) {
    case ShapeType::Plane:
      return p - v.dot(u) * u;
    case ShapeType::Cylinder:
      return s.location + v.dot(u) * u + s.radius * radialDirection(v, u);
    case ShapeType::Sphere:
      return s.location + s.radius * directionOr(v, anyPerpendicular(u));
    case ShapeType::Cone: {
      const Vec3d generator = std::cos(s.half_angle) * u + std::sin(s.half_angle) * radialDirection(v, u);
      return s.location + std::max(0.0, v.dot(generator)) * generator;
    }
    case ShapeType::Torus: {
      const Vec3d tube_centre = s.location + s.radius * radialDirection(v, u);
      return tube_centre + s.minor_radius * directionOr(p - tube_centre, u);
    }
  }
  return p;
}

double distanceToShape(const RansacShape& shape, const Vec3d& p) { return (projectOntoShape(shape, p) - p).norm(); }

RansacShape shapeToUser(const RansacShape& c, const CanonicalFrame& frame) {
  RansacShape user = c;
  user.location = frame.toUser(c.location);
  user.radius = frame.lengthToUser(c.radius);
  user.minor_radius = frame.lengthToUser(c.minor_radius);
  return user;  // directions and angles are unchanged by a uniform scale and translation
}

}  // namespace nvd::ransac
