// The analytic surfaces (fit/primitives/surface.h) and their fitters.
//
// Geometry: for all five types, closest points against a brute-force search over a dense
// parameter grid, surfacePoint(surfaceParameters(p)) == closestSurfacePoint(p), round
// trips of (u, v), and normals against the parametric derivatives.
//
// Fitters: random instances (fixed seeds) of each type in the canonical scale (radii
// 0.05-0.6, inside [-1, 1]^3), sampled on a full and on a partial patch, clean and with
// Gaussian noise sigma = 0.008 (0.5% of the 1.6 diagonal) on every coordinate and
// perturbed normals, with and without normals, normals always of random sign. Each case
// asserts the type's parameters within stated tolerances, and that the mean distance of
// the input points to the fitted surface is the noise's (0.8 sigma for |N(0, sigma)|).
// Every case prints its worst errors, so the tolerances can be read against them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

#include "fit/primitives/fit_cone.h"
#include "fit/primitives/fit_cylinder.h"
#include "fit/primitives/fit_plane.h"
#include "fit/primitives/fit_sphere.h"
#include "fit/primitives/fit_torus.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kNoiseSigma = 0.008;
constexpr double kNormalNoiseSigma = 0.1;  // per component before renormalising: ~8 degrees

// ---------------------------------------------------------------------------------------
// Random instances and samples.

Vec3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vec3d v;
  do v = Vec3d(gauss(rng), gauss(rng), gauss(rng));
  while (v.norm() < 1e-3);
  return v.normalized();
}

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Surface randomFrame(SurfaceType type, std::mt19937& rng, double location_extent = 0.3) {
  Surface s;
  s.type = type;
  s.axis = randomUnit(rng);
  s.x_direction = randomUnit(rng);
  orthonormalizeFrame(s);
  s.location = Vec3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)) * location_extent;
  return s;
}

// dP/du x dP/dv by central differences, independent of surfaceNormal.
Vec3d parametricNormal(const Surface& s, double u, double v) {
  const double h = 1e-6;
  const Vec3d du = (surfacePoint(s, u + h, v) - surfacePoint(s, u - h, v)) / (2 * h);
  const Vec3d dv = (surfacePoint(s, u, v + h) - surfacePoint(s, u, v - h)) / (2 * h);
  return du.cross(dv);
}

struct ParameterRange {
  double u0, u1, v0, v1;
};

struct Sampled {
  FitPoints input;                  // what the fitter sees
  std::vector<Vec3d> clean_points;  // the same points before noise
};

Sampled samplePatch(const Surface& s, const ParameterRange& range, int count, bool noisy, bool with_normals,
                    std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Sampled sampled;
  for (int i = 0; i < count; ++i) {
    const double u = uniform(rng, range.u0, range.u1), v = uniform(rng, range.v0, range.v1);
    const Vec3d p = surfacePoint(s, u, v);
    Vec3d n = parametricNormal(s, u, v).normalized();
    if (!n.allFinite()) n = s.axis;
    if (rng() & 1) n = -n;
    sampled.clean_points.push_back(p);
    Vec3d noisy_p = p;
    if (noisy) {
      noisy_p += kNoiseSigma * Vec3d(gauss(rng), gauss(rng), gauss(rng));
      n = (n + kNormalNoiseSigma * Vec3d(gauss(rng), gauss(rng), gauss(rng))).normalized();
    }
    sampled.input.points.push_back(noisy_p);
    if (with_normals) sampled.input.normals.push_back(n);
  }
  return sampled;
}

double meanDistance(const Surface& s, const std::vector<Vec3d>& points) {
  double sum = 0;
  for (const Vec3d& p : points) sum += surfaceDistance(s, p);
  return sum / double(points.size());
}

double unsignedAxisAngle(const Vec3d& a, const Vec3d& b) { return std::acos(std::min(1.0, std::abs(a.dot(b)))); }
double signedAxisAngle(const Vec3d& a, const Vec3d& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }
double distanceToLine(const Vec3d& p, const Vec3d& line_point, const Vec3d& direction) {
  const Vec3d d = p - line_point;
  return (d - direction * direction.dot(d)).norm();
}

void expectValidFrame(const Surface& s) {
  EXPECT_NEAR(s.axis.norm(), 1.0, 1e-9);
  EXPECT_NEAR(s.x_direction.norm(), 1.0, 1e-9);
  EXPECT_NEAR(s.axis.dot(s.x_direction), 0.0, 1e-9);
  EXPECT_TRUE(s.location.allFinite());
}

// ---------------------------------------------------------------------------------------
// Geometry of the five types.

std::vector<Surface> oneOfEachType(std::mt19937& rng) {
  std::vector<Surface> surfaces;
  Surface plane = randomFrame(SurfaceType::Plane, rng);
  surfaces.push_back(plane);
  Surface cylinder = randomFrame(SurfaceType::Cylinder, rng);
  cylinder.radius = 0.37;
  surfaces.push_back(cylinder);
  Surface cone = randomFrame(SurfaceType::Cone, rng);
  cone.semi_angle = 0.45;
  surfaces.push_back(cone);
  Surface sphere = randomFrame(SurfaceType::Sphere, rng);
  sphere.radius = 0.52;
  surfaces.push_back(sphere);
  Surface torus = randomFrame(SurfaceType::Torus, rng);
  torus.radius = 0.45;
  torus.minor_radius = 0.15;
  surfaces.push_back(torus);
  Surface spindle = randomFrame(SurfaceType::Torus, rng);  // tube crossing the axis
  spindle.radius = 0.1;
  spindle.minor_radius = 0.3;
  surfaces.push_back(spindle);
  return surfaces;
}

// Brute-force distance over a dense (u, v) grid of the part of the surface near the box.
double bruteForceDistance(const Surface& s, const Vec3d& p) {
  double u0 = 0, u1 = 2 * M_PI, v0 = 0, v1 = 2 * M_PI;
  switch (s.type) {
    case SurfaceType::Plane:
      u0 = v0 = -4;
      u1 = v1 = 4;
      break;
    case SurfaceType::Cylinder:
      v0 = -4;
      v1 = 4;
      break;
    case SurfaceType::Cone:
      v0 = 0;
      v1 = 5;
      break;
    case SurfaceType::Sphere:
      v0 = -M_PI / 2;
      v1 = M_PI / 2;
      break;
    default:
      break;
  }
  const int steps = 600;
  double best = 1e300;
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j) {
      const double u = u0 + (u1 - u0) * i / steps, v = v0 + (v1 - v0) * j / steps;
      best = std::min(best, (surfacePoint(s, u, v) - p).norm());
    }
  return best;
}

TEST(SurfaceGeometry, ClosestPointsAgreeWithBruteForceAndParameters) {
  std::mt19937 rng(11);
  for (const Surface& s : oneOfEachType(rng)) {
    SCOPED_TRACE(surfaceTypeName(s.type));
    for (int trial = 0; trial < 12; ++trial) {
      const Vec3d p = Vec3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
      const Vec3d closest = closestSurfacePoint(s, p);
      const Eigen::Vector2d uv = surfaceParameters(s, p);
      EXPECT_LT((surfacePoint(s, uv[0], uv[1]) - closest).norm(), 1e-12);
      EXPECT_NEAR(surfaceDistance(s, p), (p - closest).norm(), 1e-12);
      EXPECT_LT(surfaceDistance(s, closest), 1e-12);
      // The grid's minimum is never below the exact one, and within its resolution of it.
      const double brute = bruteForceDistance(s, p);
      EXPECT_LE(surfaceDistance(s, p), brute + 1e-12);
      EXPECT_GE(surfaceDistance(s, p), brute - 2e-3);
      if (s.type != SurfaceType::Plane) {
        EXPECT_GE(uv[0], 0.0);
        EXPECT_LT(uv[0], 2 * M_PI);
      }
    }
  }
}

TEST(SurfaceGeometry, ParametersRoundTripAndNormalsArePerpendicular) {
  std::mt19937 rng(12);
  for (const Surface& s : oneOfEachType(rng)) {
    SCOPED_TRACE(surfaceTypeName(s.type));
    for (int trial = 0; trial < 50; ++trial) {
      double u = uniform(rng, 0.01, 2 * M_PI - 0.01), v = uniform(rng, 0.01, 2 * M_PI - 0.01);
      if (s.type == SurfaceType::Plane) u = uniform(rng, -1, 1), v = uniform(rng, -1, 1);
      if (s.type == SurfaceType::Cylinder) v = uniform(rng, -1, 1);
      if (s.type == SurfaceType::Cone) v = uniform(rng, 0.05, 1.5);
      if (s.type == SurfaceType::Sphere) v = uniform(rng, -1.5, 1.5);
      const bool spindle_inner = s.type == SurfaceType::Torus && s.radius + s.minor_radius * std::cos(v) < 0.02;
      if (spindle_inner) continue;  // the self-intersecting inner part has other (u, v) too
      const Vec3d p = surfacePoint(s, u, v);
      EXPECT_LT(surfaceDistance(s, p), 1e-12);
      EXPECT_LT((closestSurfacePoint(s, p) - p).norm(), 1e-12);
      const Eigen::Vector2d uv = surfaceParameters(s, p);
      EXPECT_NEAR(uv[0], u, 1e-9);
      EXPECT_NEAR(uv[1], v, 1e-9);
      const Vec3d normal = surfaceNormal(s, p);
      EXPECT_NEAR(normal.norm(), 1.0, 1e-12);
      const double h = 1e-6;
      const Vec3d du = (surfacePoint(s, u + h, v) - surfacePoint(s, u - h, v)) / (2 * h);
      const Vec3d dv = (surfacePoint(s, u, v + h) - surfacePoint(s, u, v - h)) / (2 * h);
      EXPECT_NEAR(normal.dot(du.normalized()), 0.0, 1e-7);
      EXPECT_NEAR(normal.dot(dv.normalized()), 0.0, 1e-7);
      EXPECT_GT(normal.dot(du.cross(dv).normalized()), 1.0 - 1e-7);  // the parametrisation's sign
      // Off the surface along the normal: same foot point, distance = offset.
      const double offset = s.type == SurfaceType::Plane || s.type == SurfaceType::Cylinder ? 0.03 : 0.01;
      EXPECT_NEAR(surfaceDistance(s, p + offset * normal), offset, 1e-9);
      EXPECT_LT((closestSurfacePoint(s, p + offset * normal) - p).norm(), 1e-9);
    }
  }
}

TEST(SurfaceGeometry, ConePointsBehindTheApexAreAtTheirApexDistance) {
  Surface cone;
  cone.type = SurfaceType::Cone;
  cone.location = Vec3d(0.1, 0.2, 0.3);
  cone.semi_angle = 30 * kDegree;
  const Vec3d behind = cone.location + Vec3d(0.05, 0.0, -0.4);
  EXPECT_NEAR(surfaceDistance(cone, behind), (behind - cone.location).norm(), 1e-12);
  EXPECT_LT((closestSurfacePoint(cone, behind) - cone.location).norm(), 1e-12);
  EXPECT_NEAR(surfaceParameters(cone, behind)[1], 0.0, 1e-12);
  // On the generator at v = 1 and 0.2 outside it, along the normal.
  const Vec3d on = surfacePoint(cone, 0.0, 1.0);
  EXPECT_NEAR(surfaceDistance(cone, on + 0.2 * surfaceNormal(cone, on)), 0.2, 1e-12);
  EXPECT_NEAR(surfaceNormal(cone, on).dot(Vec3d(std::cos(30 * kDegree), 0, -std::sin(30 * kDegree))), 1.0, 1e-12);
}

TEST(SurfaceGeometry, OrthonormalizeFrame) {
  Surface s;
  s.axis = Vec3d(0, 0, 3);
  s.x_direction = Vec3d(2, 0, 5);
  orthonormalizeFrame(s);
  EXPECT_LT((s.axis - Vec3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((s.x_direction - Vec3d::UnitX()).norm(), 1e-12);
  s.axis = Vec3d(1, 1, 0);
  s.x_direction = Vec3d(-2, -2, 0);  // parallel: any perpendicular
  orthonormalizeFrame(s);
  expectValidFrame(s);
  EXPECT_NEAR(s.yDirection().norm(), 1.0, 1e-12);
}

// ---------------------------------------------------------------------------------------
// Fitters.

struct Tolerance {
  double axis_degrees = 0;     // axis (or normal) direction
  double position = 0;         // centre / apex / axis line / plane offset
  double radius_relative = 0;  // radius (sphere, cylinder, torus major and minor)
  double angle_degrees = 0;    // cone semi-angle
  double mean_distance = 0;    // mean |distance| of the input points to the fit
};

struct CaseErrors {
  double axis_degrees = 0, position = 0, radius_relative = 0, angle_degrees = 0, mean_distance = 0;
  void keepWorst(const CaseErrors& e) {
    axis_degrees = std::max(axis_degrees, e.axis_degrees);
    position = std::max(position, e.position);
    radius_relative = std::max(radius_relative, e.radius_relative);
    angle_degrees = std::max(angle_degrees, e.angle_degrees);
    mean_distance = std::max(mean_distance, e.mean_distance);
  }
};

CaseErrors compare(const Surface& truth, const Surface& fit, const std::vector<Vec3d>& points) {
  CaseErrors e;
  e.mean_distance = meanDistance(fit, points);
  auto relative = [](double a, double b) { return std::abs(a - b) / b; };
  switch (truth.type) {
    case SurfaceType::Plane:
      e.axis_degrees = unsignedAxisAngle(truth.axis, fit.axis) / kDegree;
      e.position = surfaceDistance(fit, truth.location);
      break;
    case SurfaceType::Sphere:
      e.position = (truth.location - fit.location).norm();
      e.radius_relative = relative(fit.radius, truth.radius);
      break;
    case SurfaceType::Cylinder:
      e.axis_degrees = unsignedAxisAngle(truth.axis, fit.axis) / kDegree;
      e.position = distanceToLine(truth.location, fit.location, fit.axis);
      e.radius_relative = relative(fit.radius, truth.radius);
      break;
    case SurfaceType::Cone:
      e.axis_degrees = signedAxisAngle(truth.axis, fit.axis) / kDegree;
      e.position = (truth.location - fit.location).norm();
      e.angle_degrees = std::abs(truth.semi_angle - fit.semi_angle) / kDegree;
      break;
    case SurfaceType::Torus:
      e.axis_degrees = unsignedAxisAngle(truth.axis, fit.axis) / kDegree;
      e.position = (truth.location - fit.location).norm();
      e.radius_relative = std::max(relative(fit.radius, truth.radius), relative(fit.minor_radius, truth.minor_radius));
      break;
    default:
      break;
  }
  return e;
}

using Fitter = std::function<std::optional<Surface>(const FitPoints&)>;
using TruthMaker = std::function<std::pair<Surface, ParameterRange>(std::mt19937&)>;

// Runs `trials` random instances for each of {clean, noisy} x {normals, none} and checks
// the worst errors against the tolerances.
void checkFitter(const std::string& name, const Fitter& fitter, const TruthMaker& make_truth, int count,
                 const Tolerance& clean, const Tolerance& noisy, int trials = 8, uint32_t seed = 1) {
  for (const bool is_noisy : {false, true})
    for (const bool with_normals : {true, false}) {
      std::mt19937 rng(seed + (is_noisy ? 100 : 0) + (with_normals ? 10 : 0));
      const Tolerance& tolerance = is_noisy ? noisy : clean;
      CaseErrors worst;
      int failures = 0;
      for (int trial = 0; trial < trials; ++trial) {
        const auto [truth, range] = make_truth(rng);
        const Sampled sampled = samplePatch(truth, range, count, is_noisy, with_normals, rng);
        const std::optional<Surface> fit = fitter(sampled.input);
        if (!fit) {
          ++failures;
          continue;
        }
        EXPECT_EQ(fit->type, truth.type);
        expectValidFrame(*fit);
        worst.keepWorst(compare(truth, *fit, sampled.input.points));
      }
      const std::string label = name + (is_noisy ? " noisy" : " clean") + (with_normals ? " +normals" : " -normals");
      std::printf("  %-40s axis %.2e deg  pos %.2e  radius %.2e  angle %.2e deg  mean dist %.2e\n", label.c_str(),
                  worst.axis_degrees, worst.position, worst.radius_relative, worst.angle_degrees, worst.mean_distance);
      SCOPED_TRACE(label);
      EXPECT_EQ(failures, 0);
      if (tolerance.axis_degrees > 0) {
        EXPECT_LT(worst.axis_degrees, tolerance.axis_degrees);
      }
      if (tolerance.position > 0) {
        EXPECT_LT(worst.position, tolerance.position);
      }
      if (tolerance.radius_relative > 0) {
        EXPECT_LT(worst.radius_relative, tolerance.radius_relative);
      }
      if (tolerance.angle_degrees > 0) {
        EXPECT_LT(worst.angle_degrees, tolerance.angle_degrees);
      }
      EXPECT_LT(worst.mean_distance, tolerance.mean_distance);
    }
}

// Clean: exact up to double rounding and the LM's tolerance, so about ten times the worst
// measured over every fitter and case (axis 8.5e-7 deg, which is acos's resolution near 1;
// position 3.2e-13; radius 4.0e-13 relative; cone angle 1.2e-11 deg; mean distance 2.6e-14).
// Noisy: sigma = 0.008.
const Tolerance kClean{1e-5, 3e-12, 4e-12, 1e-10, 3e-13};
// The mean |distance| of N(0, sigma) noise is 0.80 sigma; a fit that hugs the noise a
// little reads slightly below it; the wrong local minima seen in development read
// 1.1 sigma and more.
constexpr double kNoisyMeanDistance = 0.92 * kNoiseSigma;

TEST(FitPlane, FullAndPartialPatches) {
  const auto full = [](std::mt19937& rng) {
    return std::make_pair(randomFrame(SurfaceType::Plane, rng), ParameterRange{-0.5, 0.5, -0.4, 0.4});
  };
  const auto small = [](std::mt19937& rng) {  // a 0.1 x 0.1 patch
    return std::make_pair(randomFrame(SurfaceType::Plane, rng), ParameterRange{0.0, 0.1, 0.0, 0.1});
  };
  checkFitter("plane full", fitPlane, full, 2000, kClean, {0.5, 0.002, 0, 0, kNoisyMeanDistance});
  checkFitter("plane 0.1x0.1 patch", fitPlane, small, 500, kClean, {4.0, 0.005, 0, 0, kNoisyMeanDistance});
}

TEST(FitSphere, FullSphereAndCap) {
  const auto full = [](std::mt19937& rng) {
    Surface s = randomFrame(SurfaceType::Sphere, rng);
    s.radius = uniform(rng, 0.05, 0.6);
    return std::make_pair(s, ParameterRange{0, 2 * M_PI, -M_PI / 2, M_PI / 2});
  };
  const auto cap = [](std::mt19937& rng) {  // a cap of half-angle 60 degrees
    Surface s = randomFrame(SurfaceType::Sphere, rng);
    s.radius = uniform(rng, 0.2, 0.6);
    return std::make_pair(s, ParameterRange{0, 2 * M_PI, 30 * kDegree, M_PI / 2});
  };
  checkFitter("sphere full", fitSphere, full, 2000, kClean, {0, 0.003, 0.05, 0, kNoisyMeanDistance});
  checkFitter("sphere cap 60deg", fitSphere, cap, 1000, kClean, {0, 0.03, 0.05, 0, kNoisyMeanDistance});
}

TEST(FitCylinder, FullCylinderAndArcs) {
  const auto full = [](std::mt19937& rng) {
    Surface s = randomFrame(SurfaceType::Cylinder, rng);
    s.radius = uniform(rng, 0.05, 0.6);
    return std::make_pair(s, ParameterRange{0, 2 * M_PI, -0.4, 0.4});
  };
  const auto arc = [](std::mt19937& rng) {  // a 60-90 degree arc
    Surface s = randomFrame(SurfaceType::Cylinder, rng);
    s.radius = uniform(rng, 0.2, 0.6);
    const double start = uniform(rng, 0, 2 * M_PI), span = uniform(rng, 60, 90) * kDegree;
    return std::make_pair(s, ParameterRange{start, start + span, -0.3, 0.3});
  };
  const auto thin_arc = [](std::mt19937& rng) {  // small radius, 90 degrees: sagitta ~ 2 sigma
    Surface s = randomFrame(SurfaceType::Cylinder, rng);
    s.radius = uniform(rng, 0.05, 0.1);
    const double start = uniform(rng, 0, 2 * M_PI);
    return std::make_pair(s, ParameterRange{start, start + M_PI / 2, -0.3, 0.3});
  };
  checkFitter("cylinder full", fitCylinder, full, 2000, kClean, {1.5, 0.005, 0.05, 0, kNoisyMeanDistance});
  checkFitter("cylinder arc 60-90deg", fitCylinder, arc, 1000, kClean, {1.5, 0.03, 0.08, 0, kNoisyMeanDistance});
  checkFitter("cylinder r<=0.1 arc 90deg", fitCylinder, thin_arc, 1000, kClean,
              {2.0, 0.02, 0.25, 0, kNoisyMeanDistance});
}

TEST(FitCone, FullConeAndPartialPatch) {
  const auto full = [](std::mt19937& rng) {
    Surface s = randomFrame(SurfaceType::Cone, rng);
    s.semi_angle = uniform(rng, 10, 60) * kDegree;
    return std::make_pair(s, ParameterRange{0, 2 * M_PI, 0.2, 0.8});
  };
  const auto partial = [](std::mt19937& rng) {  // a 90 degree sector away from the apex
    Surface s = randomFrame(SurfaceType::Cone, rng);
    s.semi_angle = uniform(rng, 15, 60) * kDegree;
    const double start = uniform(rng, 0, 2 * M_PI);
    return std::make_pair(s, ParameterRange{start, start + M_PI / 2, 0.3, 0.9});
  };
  checkFitter("cone full", fitCone, full, 2000, kClean, {2.0, 0.03, 0, 1.5, kNoisyMeanDistance});
  checkFitter("cone 90deg sector", fitCone, partial, 1000, kClean, {6.0, 0.1, 0, 5.0, kNoisyMeanDistance});
}

TEST(FitTorus, RingAndFillets) {
  const auto ring = [](std::mt19937& rng) {
    Surface s = randomFrame(SurfaceType::Torus, rng);
    s.radius = uniform(rng, 0.3, 0.6);
    s.minor_radius = uniform(rng, 0.05, 0.2);
    return std::make_pair(s, ParameterRange{0, 2 * M_PI, 0, 2 * M_PI});
  };
  // A rounded edge around a hole of radius R - r: the quarter tube facing up and inwards.
  const auto hole_fillet = [](std::mt19937& rng) {
    Surface s = randomFrame(SurfaceType::Torus, rng);
    s.minor_radius = uniform(rng, 0.05, 0.12);
    s.radius = s.minor_radius + uniform(rng, 0.1, 0.4);
    return std::make_pair(s, ParameterRange{0, 2 * M_PI, M_PI / 2, M_PI});
  };
  // The corner of a rounded box edge: a quarter tube over a quarter turn.
  const auto corner_fillet = [](std::mt19937& rng) {
    Surface s = randomFrame(SurfaceType::Torus, rng);
    s.minor_radius = uniform(rng, 0.08, 0.15);
    s.radius = uniform(rng, 0.25, 0.5);
    const double start = uniform(rng, 0, 2 * M_PI);
    return std::make_pair(s, ParameterRange{start, start + M_PI / 2, 0, M_PI / 2});
  };
  checkFitter("torus ring", fitTorus, ring, 2000, kClean, {1.0, 0.005, 0.05, 0, kNoisyMeanDistance});
  checkFitter("torus hole fillet", fitTorus, hole_fillet, 1500, kClean, {1.5, 0.015, 0.15, 0, kNoisyMeanDistance});
  checkFitter("torus corner fillet", fitTorus, corner_fillet, 1000, kClean, {5.0, 0.05, 0.15, 0, kNoisyMeanDistance});
}

TEST(SurfaceFitters, FrameConventions) {
  // Cylinder location is the axis point nearest the centroid; the patch lies at u ~ pi.
  std::mt19937 rng(5);
  Surface truth = randomFrame(SurfaceType::Cylinder, rng);
  truth.radius = 0.3;
  const Sampled sampled = samplePatch(truth, {0.3, 1.5, 0.1, 0.5}, 500, false, true, rng);
  const auto cylinder = fitCylinder(sampled.input);
  ASSERT_TRUE(cylinder);
  Vec3d centroid = Vec3d::Zero();
  for (const Vec3d& p : sampled.input.points) centroid += p;
  centroid /= double(sampled.input.size());
  EXPECT_NEAR(cylinder->axis.dot(centroid - cylinder->location), 0.0, 1e-9);
  EXPECT_NEAR(surfaceParameters(*cylinder, centroid)[0], M_PI, 1e-6);
  // A cone's axis opens towards its points.
  Surface cone_truth = randomFrame(SurfaceType::Cone, rng);
  cone_truth.semi_angle = 0.5;
  const auto cone = fitCone(samplePatch(cone_truth, {0, 2 * M_PI, 0.2, 0.6}, 800, false, false, rng).input);
  ASSERT_TRUE(cone);
  EXPECT_GT(cone->axis.dot(cone_truth.axis), 0.999);
}

TEST(SurfaceFitters, DegenerateInputsGiveNullopt) {
  const std::vector<Fitter> fitters = {fitPlane, fitSphere, fitCylinder, fitCone, fitTorus};
  FitPoints empty;
  FitPoints few;
  for (int i = 0; i < 3; ++i) few.points.push_back(Vec3d(i, i * i, 0.5 * i));
  FitPoints collinear, coincident, not_finite;
  for (int i = 0; i < 200; ++i) {
    collinear.points.push_back(Vec3d(0.1, 0.2, 0.3) + (i / 200.0) * Vec3d(1, -2, 0.5).normalized());
    collinear.normals.push_back(Vec3d(1, 0.5, 0).normalized());
    coincident.points.push_back(Vec3d(0.3, -0.1, 0.2));
    not_finite.points.push_back(Vec3d(std::cos(i), std::sin(i), i * 0.01));
  }
  not_finite.points[17] = Vec3d(std::nan(""), 0, 0);
  for (size_t k = 0; k < fitters.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_FALSE(fitters[k](empty));
    EXPECT_FALSE(fitters[k](collinear));
    EXPECT_FALSE(fitters[k](coincident));
    EXPECT_FALSE(fitters[k](not_finite));
    if (k > 0) {
      EXPECT_FALSE(fitters[k](few));
    }
  }
  // A plane has no sphere (coplanar) and no cone (semi-angle 90 degrees, or a flat line in
  // meridian coordinates); a cylinder has no cone (semi-angle 0).
  std::mt19937 rng(3);
  const Surface plane = randomFrame(SurfaceType::Plane, rng);
  const Sampled on_plane = samplePatch(plane, {-0.5, 0.5, -0.5, 0.5}, 500, false, true, rng);
  EXPECT_FALSE(fitSphere(on_plane.input));
  Surface cylinder = randomFrame(SurfaceType::Cylinder, rng);
  cylinder.radius = 0.3;
  const Sampled on_cylinder = samplePatch(cylinder, {0, 2 * M_PI, -0.4, 0.4}, 1000, false, true, rng);
  EXPECT_FALSE(fitCone(on_cylinder.input));
  // Whatever a plane gives the curved fitters, it is finite and in range.
  for (const Fitter& fitter : {Fitter(fitCylinder), Fitter(fitCone), Fitter(fitTorus)}) {
    if (const auto s = fitter(on_plane.input)) {
      expectValidFrame(*s);
      EXPECT_LE(s->radius, 100.0);
      EXPECT_LE(s->minor_radius, 100.0);
    }
  }
}

TEST(SurfaceFitters, TimingFor5000Points) {
  std::mt19937 rng(99);
  struct Timed {
    const char* name;
    Fitter fitter;
    Surface truth;
    ParameterRange range;
  };
  Surface plane = randomFrame(SurfaceType::Plane, rng);
  Surface sphere = randomFrame(SurfaceType::Sphere, rng);
  sphere.radius = 0.4;
  Surface cylinder = randomFrame(SurfaceType::Cylinder, rng);
  cylinder.radius = 0.3;
  Surface cone = randomFrame(SurfaceType::Cone, rng);
  cone.semi_angle = 0.5;
  Surface torus = randomFrame(SurfaceType::Torus, rng);
  torus.radius = 0.4;
  torus.minor_radius = 0.1;
  const std::vector<Timed> cases = {
      {"plane", fitPlane, plane, {-0.5, 0.5, -0.5, 0.5}},
      {"sphere", fitSphere, sphere, {0, 2 * M_PI, -1.5, 1.5}},
      {"cylinder", fitCylinder, cylinder, {0, 2 * M_PI, -0.4, 0.4}},
      {"cone", fitCone, cone, {0, 2 * M_PI, 0.2, 0.8}},
      {"torus", fitTorus, torus, {0, 2 * M_PI, 0, 2 * M_PI}},
  };
  for (const bool with_normals : {true, false})
    for (const Timed& c : cases) {
      const Sampled sampled = samplePatch(c.truth, c.range, 5000, true, with_normals, rng);
      const int repeats = 5;
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < repeats; ++i) EXPECT_TRUE(c.fitter(sampled.input));
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / repeats;
      std::printf("  %-9s 5000 noisy points %s normals: %.2f ms per fit\n", c.name, with_normals ? "with" : "   no",
                  ms);
      EXPECT_LT(ms, 100.0);  // a loose bound for a loaded machine; the target is a few ms
    }
}

}  // namespace
}  // namespace nvd::fit
