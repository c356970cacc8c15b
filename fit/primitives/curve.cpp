// Geometry of a fitted curve (fit/curve.h), in OpenCASCADE's parametrisations.
//
// Line and circle have closed-form closest points. The ellipse does not: with the point
// expressed in the ellipse's frame and reflected into the first quadrant (u, v >= 0), the
// closest point is x = a^2 u / (s + a^2), y = b^2 v / (s + b^2), where s is the Lagrange
// multiplier of min |(x, y) - (u, v)|^2 subject to (x/a)^2 + (y/b)^2 = 1. Substituting gives
// one equation in s:  F(s) = (a u / (s + a^2))^2 + (b v / (s + b^2))^2 - 1 = 0. For v > 0,
// F is strictly decreasing and convex on (-b^2, inf) and has a single root there, which is
// the true closest point (the other critical points of the distance lie outside that
// interval). Newton on a convex decreasing function started left of the root climbs to it
// monotonically and quadratically, so we start at s = 0 (the point is on the ellipse when
// F(0) = 0) or, for points inside, at the first Newton iterate from 0 (left of the root by
// convexity), clamped to s >= -b^2 + b v where F >= 0 always holds. Points on the major
// axis (v = 0) are solved in closed form. The ellipse's length is an elliptic integral,
// computed by adaptive Gauss-Legendre quadrature (the integrand has a sharp minimum near
// t = 0, pi for flat ellipses, so fixed panels would be either slow or inaccurate).
#include "fit/primitives/curve.h"

#include <Eigen/Geometry>  // Vec3d::cross, used by Curve::yDirection
#include <algorithm>
#include <cmath>
#include <limits>

namespace nvd::fit {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double wrapToTwoPi(double t) {
  if (t >= 0.0 && t < kTwoPi) return t;
  if (t < 0.0 && t >= -kTwoPi) t += kTwoPi;  // atan2's range: no fmod needed
  else t = std::fmod(t, kTwoPi) + (t < 0.0 ? kTwoPi : 0.0);
  return t < kTwoPi ? t : 0.0;  // a tiny negative t rounds up to 2 pi
}

// Closest point of the origin-centred ellipse (x/a)^2 + (y/b)^2 = 1 (a >= b > 0) to the
// first-quadrant point (u, v).
Eigen::Vector2d closestOnEllipseFirstQuadrant(double a, double b, double u, double v) {
  const double a2 = a * a, b2 = b * b;
  if (v <= 0.0) {
    // On the major axis: inside the evolute's cusp the foot point leaves the axis.
    const double cusp = (a2 - b2) / a;
    if (u < cusp) {
      const double x = a2 * u / (a2 - b2);
      const double ratio = x / a;
      return {x, b * std::sqrt(std::max(0.0, 1.0 - ratio * ratio))};
    }
    return {a, 0.0};
  }
  // Solved in w = s + b^2 (> 0): for points near the major axis inside the evolute, s + b^2
  // is tiny and would be lost to cancellation if formed from s.
  const double gap = a2 - b2;
  auto value = [&](double w, double& derivative) {
    const double pa = a * u / (w + gap), pb = b * v / w;
    derivative = -2.0 * (pa * pa / (w + gap) + pb * pb / w);
    return pa * pa + pb * pb - 1.0;
  };
  const double w_low = b * v;  // F(w_low) >= 0
  double derivative = 0.0;
  double w = b2;               // s = 0: the point itself is on the ellipse when F = 0
  double f = value(w, derivative);
  if (f < 0.0) {
    w = std::max(w_low, w - f / derivative);
    f = value(w, derivative);
  }
  for (int iteration = 0; iteration < 100 && f > 0.0; ++iteration) {
    const double next = w - f / derivative;
    if (!(next > w)) break;  // converged to rounding
    w = next;
    f = value(w, derivative);
  }
  return {a2 * u / (w + gap), b2 * v / w};
}

// Closest point of the ellipse to (x, y) in its own frame (any quadrant).
Eigen::Vector2d closestOnEllipse(double a, double b, double x, double y) {
  const Eigen::Vector2d q = closestOnEllipseFirstQuadrant(a, b, std::abs(x), std::abs(y));
  return {std::copysign(q.x(), x), std::copysign(q.y(), y)};
}

struct PlaneCoordinates {
  double x, y, z;
};

PlaneCoordinates toConicFrame(const Curve& c, const Vec3d& p) {
  const Vec3d q = p - c.location;
  return {q.dot(c.x_direction), q.dot(c.yDirection()), q.dot(c.direction)};
}

// Ellipse semi-axes with a >= b > 0 as the closest-point solver wants them; the returned
// flag says whether the roles of X and Y are swapped (a fitter mid-iteration may hold a < b).
struct OrderedAxes {
  double major, minor;
  bool swapped;
};

OrderedAxes orderedAxes(const Curve& c) {
  const double a = std::abs(c.radius), b = std::abs(c.minor_radius);
  if (a >= b) return {a, b, false};
  return {b, a, true};
}

// Ellipse: the closest point in the frame, as (x, y) in X/Y coordinates.
Eigen::Vector2d ellipseFoot(const Curve& c, double x, double y) {
  const OrderedAxes axes = orderedAxes(c);
  if (axes.minor <= 0.0) {  // degenerate: a segment along the major axis
    const double along = std::clamp(axes.swapped ? y : x, -axes.major, axes.major);
    return axes.swapped ? Eigen::Vector2d(0.0, along) : Eigen::Vector2d(along, 0.0);
  }
  if (!axes.swapped) return closestOnEllipse(axes.major, axes.minor, x, y);
  const Eigen::Vector2d q = closestOnEllipse(axes.major, axes.minor, y, x);
  return {q.y(), q.x()};
}

double ellipseSpeed(double a, double b, double t) {
  const double s = std::sin(t), c = std::cos(t);
  return std::sqrt(a * a * s * s + b * b * c * c);
}

// 5-point Gauss-Legendre on [lo, hi].
double gauss5(double a, double b, double lo, double hi) {
  static const double nodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                  0.9061798459386640};
  static const double weights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                    0.2369268850561891, 0.2369268850561891};
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += weights[i] * ellipseSpeed(a, b, mid + half * nodes[i]);
  return sum * half;
}

double adaptiveEllipseArc(double a, double b, double lo, double hi, double whole, double tolerance, int depth) {
  const double mid = 0.5 * (lo + hi);
  const double left = gauss5(a, b, lo, mid), right = gauss5(a, b, mid, hi);
  if (depth <= 0 || std::abs(left + right - whole) <= tolerance) return left + right;
  return adaptiveEllipseArc(a, b, lo, mid, left, 0.5 * tolerance, depth - 1) +
         adaptiveEllipseArc(a, b, mid, hi, right, 0.5 * tolerance, depth - 1);
}

double ellipseArcLength(double a, double b, double t0, double t1) {
  if (t1 < t0) std::swap(t0, t1);
  if (t1 == t0) return 0.0;
  // Start from quarter-period panels so the adaptive refinement sees every sharp region.
  const int panels = std::max(1, int(std::ceil((t1 - t0) / (0.25 * M_PI))));
  const double step = (t1 - t0) / panels;
  // Per panel, relative to its length: the tolerance halves with the panel, like the
  // rounding error of the sums it is compared with, so the refinement never chases noise.
  const double tolerance = 1e-13 * std::max(a, 1e-300) * step;
  double total = 0.0;
  for (int i = 0; i < panels; ++i) {
    const double lo = t0 + i * step, hi = (i + 1 == panels) ? t1 : lo + step;
    total += adaptiveEllipseArc(a, b, lo, hi, gauss5(a, b, lo, hi), tolerance, 24);
  }
  return total;
}

// Polyline ("Other"): the point at a fractional sample index, clamped to the polyline.
Vec3d polylinePoint(const std::vector<Vec3d>& samples, double t) {
  if (samples.empty()) return Vec3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const int last_index = int(samples.size()) - 1;
  if (last_index == 0 || !(t > 0.0)) return samples.front();
  if (t >= last_index) return samples.back();
  const int i = int(std::floor(t));
  const double f = t - i;
  return (1.0 - f) * samples[i] + f * samples[i + 1];
}

// Polyline: (distance, fractional index) of the closest point.
std::pair<double, double> polylineClosest(const std::vector<Vec3d>& samples, const Vec3d& p) {
  if (samples.empty()) return {std::numeric_limits<double>::infinity(), 0.0};
  double best_squared = (p - samples.front()).squaredNorm(), best_t = 0.0;
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    const Vec3d segment = samples[i + 1] - samples[i];
    const double length_squared = segment.squaredNorm();
    const double f = length_squared > 0.0 ? std::clamp((p - samples[i]).dot(segment) / length_squared, 0.0, 1.0) : 0.0;
    const double d = (p - (samples[i] + f * segment)).squaredNorm();
    if (d < best_squared) {
      best_squared = d;
      best_t = double(i) + f;
    }
  }
  return {std::sqrt(best_squared), best_t};
}

double polylineLength(const std::vector<Vec3d>& samples, double t0, double t1) {
  if (samples.size() < 2) return 0.0;
  const double last_index = double(samples.size() - 1);
  t0 = std::clamp(t0, 0.0, last_index);
  t1 = std::clamp(t1, 0.0, last_index);
  if (t1 < t0) std::swap(t0, t1);
  double length = 0.0;
  double t = t0;
  while (t < t1) {
    const double next = std::min(t1, std::floor(t) + 1.0);
    length += (polylinePoint(samples, next) - polylinePoint(samples, t)).norm();
    t = next;
  }
  return length;
}

}  // namespace

bool Curve::closed() const {
  if (type != CurveType::Circle && type != CurveType::Ellipse) return false;
  return last - first >= kTwoPi - 1e-9;
}

double curveDistance(const Curve& c, const Vec3d& p) {
  switch (c.type) {
    case CurveType::Line: {
      const Vec3d q = p - c.location;
      return (q - q.dot(c.direction) * c.direction).norm();
    }
    case CurveType::Circle: {
      const PlaneCoordinates q = toConicFrame(c, p);
      const double radial = std::sqrt(q.x * q.x + q.y * q.y) - c.radius;
      return std::sqrt(radial * radial + q.z * q.z);
    }
    case CurveType::Ellipse: {
      const PlaneCoordinates q = toConicFrame(c, p);
      const Eigen::Vector2d foot = ellipseFoot(c, q.x, q.y);
      const double dx = q.x - foot.x(), dy = q.y - foot.y();
      return std::sqrt(dx * dx + dy * dy + q.z * q.z);  // canonical scale: no overflow to guard
    }
    case CurveType::Other:
      return polylineClosest(c.samples, p).first;
  }
  return std::numeric_limits<double>::infinity();
}

double curveParameter(const Curve& c, const Vec3d& p) {
  switch (c.type) {
    case CurveType::Line:
      return (p - c.location).dot(c.direction);
    case CurveType::Circle: {
      const PlaneCoordinates q = toConicFrame(c, p);
      if (q.x == 0.0 && q.y == 0.0) return 0.0;  // on the axis: every point is as close
      return wrapToTwoPi(std::atan2(q.y, q.x));
    }
    case CurveType::Ellipse: {
      const PlaneCoordinates q = toConicFrame(c, p);
      const Eigen::Vector2d foot = ellipseFoot(c, q.x, q.y);
      const double a = std::abs(c.radius), b = std::abs(c.minor_radius);
      if (a <= 0.0 && b <= 0.0) return 0.0;
      // cos t = x / a, sin t = y / b; a vanishing semi-axis leaves only the other's sign.
      const double cos_t = a > 0.0 ? foot.x() / a : 0.0, sin_t = b > 0.0 ? foot.y() / b : 0.0;
      return wrapToTwoPi(std::atan2(sin_t, cos_t));
    }
    case CurveType::Other:
      return polylineClosest(c.samples, p).second;
  }
  return 0.0;
}

Vec3d curvePoint(const Curve& c, double t) {
  switch (c.type) {
    case CurveType::Line:
      return c.location + t * c.direction;
    case CurveType::Circle:
      return c.location + c.radius * (std::cos(t) * c.x_direction + std::sin(t) * c.yDirection());
    case CurveType::Ellipse:
      return c.location + c.radius * std::cos(t) * c.x_direction + c.minor_radius * std::sin(t) * c.yDirection();
    case CurveType::Other:
      return polylinePoint(c.samples, t);
  }
  return c.location;
}

double curveLength(const Curve& c) {
  switch (c.type) {
    case CurveType::Line:
      return std::abs(c.last - c.first) * c.direction.norm();
    case CurveType::Circle:
      return std::abs(c.last - c.first) * std::abs(c.radius);
    case CurveType::Ellipse:
      return ellipseArcLength(std::abs(c.radius), std::abs(c.minor_radius), c.first, c.last);
    case CurveType::Other:
      return polylineLength(c.samples, c.first, c.last);
  }
  return 0.0;
}

}  // namespace nvd::fit
