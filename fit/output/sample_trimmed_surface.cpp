#include "fit/output/sample_trimmed_surface.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/kd_tree.h"

namespace nvd::fit {

namespace {

// Smallest interval [start, start + length] (mod 2 pi) holding every angle: the complement
// of the largest gap between sorted angles.
std::pair<double, double> angularRange(std::vector<double> angles) {
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back(), start = angles.front();
  for (size_t i = 1; i < angles.size(); ++i)
    if (angles[i] - angles[i - 1] > gap) {
      gap = angles[i] - angles[i - 1];
      start = angles[i];
    }
  return {start, 2 * M_PI - gap};
}

double areaElement(const Surface& s, double u, double v) {
  switch (s.type) {
    case SurfaceType::Plane: return 1.0;
    case SurfaceType::Cylinder: return s.radius;
    case SurfaceType::Cone: return std::abs(v) * std::sin(s.semi_angle);
    case SurfaceType::Sphere: return s.radius * s.radius * std::cos(v);
    case SurfaceType::Torus: return s.minor_radius * (s.radius + s.minor_radius * std::cos(v));
    case SurfaceType::Other: break;
  }
  return 0.0;
}

// The closest point of the trimmed curve to p, and the curve's unit tangent there; false when
// the closest point of the untrimmed curve lies outside the trim.
bool closestTrimmedPoint(const Curve& c, const Vec3d& p, Vec3d& point, Vec3d& tangent) {
  double t = curveParameter(c, p);
  if (c.type == CurveType::Circle || c.type == CurveType::Ellipse) {
    if (!c.closed()) {
      while (t < c.first) t += 2 * M_PI;
      while (t > c.first + 2 * M_PI) t -= 2 * M_PI;
      if (t > c.last) return false;
    }
  } else if (t < c.first || t > c.last) {
    return false;
  }
  point = curvePoint(c, t);
  const double dt = c.type == CurveType::Other ? 0.5 : 1e-4 * std::max(1.0, std::abs(c.last - c.first));
  tangent = curvePoint(c, t + dt) - curvePoint(c, t - dt);
  const double n = tangent.norm();
  if (!(n > 0)) return false;
  tangent /= n;
  return true;
}

}  // namespace

std::vector<Vec3d> sampleTrimmedSurface(const Surface& s, const std::vector<Vec3d>& support,
                                        const std::vector<const Curve*>& curves, double reach, double density,
                                        uint64_t seed) {
  std::vector<Vec3d> out;
  if (support.empty() || !(density > 0)) return out;
  std::vector<double> us, vs;
  for (const auto& p : support) {
    const Eigen::Vector2d uv = surfaceParameters(s, p);
    us.push_back(uv[0]);
    vs.push_back(uv[1]);
  }
  const bool u_periodic = s.type != SurfaceType::Plane, v_periodic = s.type == SurfaceType::Torus;
  // A margin of `reach` in space, in each parameter's units.
  double u_speed = 1.0, v_speed = 1.0;  // upper bounds of |dP/du|, |dP/dv|
  switch (s.type) {
    case SurfaceType::Plane: break;
    case SurfaceType::Cylinder: u_speed = s.radius; break;
    case SurfaceType::Cone: {
      const double vmax = std::max(std::abs(*std::min_element(vs.begin(), vs.end())),
                                   std::abs(*std::max_element(vs.begin(), vs.end()))) + reach;
      u_speed = std::max(vmax * std::sin(s.semi_angle), 1e-6);
      break;
    }
    case SurfaceType::Sphere: u_speed = v_speed = s.radius; break;
    case SurfaceType::Torus: u_speed = s.radius + s.minor_radius; v_speed = s.minor_radius; break;
    case SurfaceType::Other: return out;
  }
  auto range = [&](std::vector<double>& values, bool periodic, double speed) {
    if (periodic) {
      auto [start, length] = angularRange(values);
      const double margin = reach / speed;
      if (length + 2 * margin >= 2 * M_PI) return std::pair<double, double>{0.0, 2 * M_PI};
      return std::pair<double, double>{start - margin, length + 2 * margin};
    }
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return std::pair<double, double>{*lo - reach / speed, *hi - *lo + 2 * reach / speed};
  };
  auto [u0, ul] = range(us, u_periodic, u_speed);
  auto [v0, vl] = range(vs, v_periodic, v_speed);
  if (s.type == SurfaceType::Sphere) {
    v0 = std::max(v0, -M_PI / 2);
    vl = std::min(vl, M_PI / 2 - v0);
  }
  if (s.type == SurfaceType::Cone) {  // the nappe starts at the apex
    if (v0 < 0) {
      vl += v0;
      v0 = 0;
    }
  }
  const double spacing = 1.0 / std::sqrt(density);
  const double du = std::min(ul, 0.2 * spacing / u_speed), dv = std::min(vl, 0.2 * spacing / v_speed);
  const long nu = std::max(1L, long(std::ceil(ul / du))), nv = std::max(1L, long(std::ceil(vl / dv)));
  const double cu = ul / double(nu), cv = vl / double(nv);
  if (double(nu) * double(nv) > 4e8) return out;  // a degenerate fit; never sample forever
  std::vector<Vec3f> pf;
  pf.reserve(support.size());
  for (const auto& p : support) pf.push_back(p.cast<float>());
  const KdTree tree(pf);
  const float reach2 = float(reach * reach);
  // Which side of its nearest curve a sample is on, against the support near that curve.
  auto onSupportSide = [&](const Vec3d& p) {
    double best = 2 * reach;
    Vec3d c, t;
    for (const Curve* curve : curves) {
      Vec3d cp, ct;
      if (!closestTrimmedPoint(*curve, p, cp, ct)) continue;
      const double d = (cp - p).norm();
      if (d < best) best = d, c = cp, t = ct;
    }
    if (best >= 2 * reach) return true;
    const Vec3d across = surfaceNormal(s, c).cross(t);
    Vec3d mean = Vec3d::Zero();
    int count = 0;
    tree.forEachWithin(c.cast<float>(), float(3 * reach), [&](int i) {
      mean += support[i];
      ++count;
    });
    if (count == 0) return true;
    const double side = across.dot(mean / count - c);
    return side * across.dot(p - c) >= 0;
  };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (long i = 0; i < nu; ++i)
    for (long j = 0; j < nv; ++j) {
      const double u = u0 + (double(i) + unit(rng)) * cu, v = v0 + (double(j) + unit(rng)) * cv;
      if (unit(rng) >= areaElement(s, u, v) * cu * cv * density) continue;
      const Vec3d p = surfacePoint(s, u, v);
      if (tree.nearest(p.cast<float>()).first > reach2) continue;
      if (onSupportSide(p)) out.push_back(p);
    }
  return out;
}

}  // namespace nvd::fit
