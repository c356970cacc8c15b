// Closest points, normals and (u, v) of the five analytic surfaces, in OpenCASCADE's
// parametrisations (see surface.h).
//
// Every surface but the plane is a surface of revolution about L + t Z, so a point p is
// first reduced to its meridian coordinates: h = Z.(p - L) along the axis, rho >= 0 its
// distance from the axis and e the unit radial direction (u = atan2(Y.e, X.e)). The 3-D
// closest-point problem is then the 2-D one of the meridian curve in the (rho, h)
// half-plane: a vertical line (cylinder), a ray from the origin at angle a from the
// h axis (cone), a circle about the origin (sphere) or about (R, 0) (torus). For a torus
// whose tube crosses the axis (R < r) the mirrored meridian circle about (-R, 0), i.e. the
// opposite half-plane, can be nearer, so both are tried.
#include "fit/primitives/surface.h"

#include <Eigen/Geometry>
#include <cmath>

namespace nvd::fit {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double wrapAngle(double angle) {
  if (angle < 0) angle += kTwoPi;
  if (angle >= kTwoPi) angle -= kTwoPi;
  return angle;
}

struct Meridian {
  double h = 0;    // coordinate along the axis
  double rho = 0;  // distance from the axis
  Vec3d radial;    // unit, from the axis towards p (x_direction when p is on the axis)
  double u = 0;    // angle of `radial` in [0, 2 pi)
};

Meridian meridianOf(const Surface& s, const Vec3d& p) {
  const Vec3d d = p - s.location;
  Meridian m;
  m.h = s.axis.dot(d);
  const Vec3d off_axis = d - m.h * s.axis;
  m.rho = off_axis.norm();
  const double x = s.x_direction.dot(off_axis), y = s.yDirection().dot(off_axis);
  if (m.rho > 1e-300 && (x != 0 || y != 0)) {
    m.radial = off_axis / m.rho;
    m.u = wrapAngle(std::atan2(y, x));
  } else {
    m.radial = s.x_direction;
    m.u = 0;
  }
  return m;
}

// The torus meridian circle nearer to p: on p's own side of the axis (sign +1) or on the
// opposite side (sign -1, only nearer when the tube crosses the axis).
struct TorusFoot {
  Vec3d radial;
  double u = 0, v = 0;
  double tube_distance = 0;  // distance from p to the tube's core circle
};

TorusFoot torusFoot(const Surface& s, const Vec3d& p) {
  const Meridian m = meridianOf(s, p);
  TorusFoot foot;
  foot.radial = m.radial;
  foot.u = m.u;
  double a = m.rho;  // radial coordinate in the chosen half-plane
  const double own = std::hypot(m.rho - s.radius, m.h);
  const double opposite = std::hypot(-m.rho - s.radius, m.h);
  if (opposite < own) {
    foot.radial = -m.radial;
    foot.u = wrapAngle(m.u + M_PI);
    a = -m.rho;
  }
  foot.tube_distance = std::min(own, opposite);
  foot.v = (a - s.radius == 0 && m.h == 0) ? 0.0 : wrapAngle(std::atan2(m.h, a - s.radius));
  return foot;
}

Vec3d radialDirection(const Surface& s, double u) { return std::cos(u) * s.x_direction + std::sin(u) * s.yDirection(); }

}  // namespace

Eigen::Vector2d surfaceParameters(const Surface& s, const Vec3d& p) {
  switch (s.type) {
    case SurfaceType::Plane: {
      const Vec3d d = p - s.location;
      return {s.x_direction.dot(d), s.yDirection().dot(d)};
    }
    case SurfaceType::Cylinder: {
      const Meridian m = meridianOf(s, p);
      return {m.u, m.h};
    }
    case SurfaceType::Cone: {
      const Meridian m = meridianOf(s, p);
      const double along_generator = m.rho * std::sin(s.semi_angle) + m.h * std::cos(s.semi_angle);
      return {m.u, std::max(0.0, along_generator)};
    }
    case SurfaceType::Sphere: {
      const Meridian m = meridianOf(s, p);
      const double v = (m.rho == 0 && m.h == 0) ? 0.0 : std::atan2(m.h, m.rho);
      return {m.u, v};
    }
    case SurfaceType::Torus: {
      const TorusFoot foot = torusFoot(s, p);
      return {foot.u, foot.v};
    }
    case SurfaceType::Other:
      break;
  }
  return {0.0, 0.0};
}

Vec3d surfacePoint(const Surface& s, double u, double v) {
  switch (s.type) {
    case SurfaceType::Plane:
      return s.location + u * s.x_direction + v * s.yDirection();
    case SurfaceType::Cylinder:
      return s.location + s.radius * radialDirection(s, u) + v * s.axis;
    case SurfaceType::Cone:
      return s.location + v * std::sin(s.semi_angle) * radialDirection(s, u) + v * std::cos(s.semi_angle) * s.axis;
    case SurfaceType::Sphere:
      return s.location + s.radius * std::cos(v) * radialDirection(s, u) + s.radius * std::sin(v) * s.axis;
    case SurfaceType::Torus:
      return s.location + (s.radius + s.minor_radius * std::cos(v)) * radialDirection(s, u) +
             s.minor_radius * std::sin(v) * s.axis;
    case SurfaceType::Other:
      break;
  }
  return s.location;
}

Vec3d closestSurfacePoint(const Surface& s, const Vec3d& p) {
  if (s.type == SurfaceType::Plane) return p - s.axis * s.axis.dot(p - s.location);
  if (s.type == SurfaceType::Other) return p;
  const Eigen::Vector2d uv = surfaceParameters(s, p);
  return surfacePoint(s, uv[0], uv[1]);
}

double surfaceDistance(const Surface& s, const Vec3d& p) {
  switch (s.type) {
    case SurfaceType::Plane:
      return std::abs(s.axis.dot(p - s.location));
    case SurfaceType::Cylinder:
      return std::abs(meridianOf(s, p).rho - s.radius);
    case SurfaceType::Cone: {
      const Meridian m = meridianOf(s, p);
      const double sin_a = std::sin(s.semi_angle), cos_a = std::cos(s.semi_angle);
      if (m.rho * sin_a + m.h * cos_a < 0) return std::hypot(m.rho, m.h);  // behind the apex
      return std::abs(m.rho * cos_a - m.h * sin_a);
    }
    case SurfaceType::Sphere:
      return std::abs((p - s.location).norm() - s.radius);
    case SurfaceType::Torus:
      return std::abs(torusFoot(s, p).tube_distance - s.minor_radius);
    case SurfaceType::Other:
      break;
  }
  return 0.0;
}

Vec3d surfaceNormal(const Surface& s, const Vec3d& p) {
  const Eigen::Vector2d uv = surfaceParameters(s, p);
  const double u = uv[0], v = uv[1];
  switch (s.type) {
    case SurfaceType::Plane:
      return s.axis;
    case SurfaceType::Cylinder:
      return radialDirection(s, u);
    case SurfaceType::Cone:
      // dP/du x dP/dv = v sin a (cos a e - sin a Z); its direction is kept at the apex.
      return std::cos(s.semi_angle) * radialDirection(s, u) - std::sin(s.semi_angle) * s.axis;
    case SurfaceType::Sphere:
      return std::cos(v) * radialDirection(s, u) + std::sin(v) * s.axis;
    case SurfaceType::Torus: {
      // dP/du x dP/dv = r (R + r cos v)(cos v e + sin v Z): flips where the tube crosses the axis.
      const Vec3d tube_normal = std::cos(v) * radialDirection(s, u) + std::sin(v) * s.axis;
      return s.radius + s.minor_radius * std::cos(v) < 0 ? Vec3d(-tube_normal) : tube_normal;
    }
    case SurfaceType::Other:
      break;
  }
  return s.axis;
}

void orthonormalizeFrame(Surface& s) {
  const double axis_norm = s.axis.norm();
  s.axis = (axis_norm > 0 && std::isfinite(axis_norm)) ? Vec3d(s.axis / axis_norm) : Vec3d::UnitZ();
  Vec3d x = s.x_direction - s.axis * s.axis.dot(s.x_direction);
  const double x_norm = x.norm();
  if (!(x_norm > 1e-9 * std::max(1.0, s.x_direction.norm())))
    x = s.axis.unitOrthogonal();
  else
    x /= x_norm;
  s.x_direction = x;
}

double surfaceSide(const Surface& s, const Vec3d& p) {
  const Vec3d q = p - s.location;
  switch (s.type) {
    case SurfaceType::Plane: return s.axis.dot(q);
    case SurfaceType::Cylinder: return (q - q.dot(s.axis) * s.axis).norm() - s.radius;
    case SurfaceType::Sphere: return q.norm() - s.radius;
    case SurfaceType::Torus: {
      const double z = q.dot(s.axis);
      const double rho = (q - z * s.axis).norm();
      return std::hypot(rho - s.radius, z) - s.minor_radius;
    }
    case SurfaceType::Cone: {
      const bool inside = q.dot(s.axis) > q.norm() * std::cos(s.semi_angle);
      const double d = surfaceDistance(s, p);
      return inside ? -d : d;
    }
    case SurfaceType::Other: break;
  }
  return 0.0;
}

}  // namespace nvd::fit
