// The curve side of fit/: curve geometry (closest points against dense brute force, lengths
// against numeric integration), the line / circle / ellipse fitters on synthetic samples in
// canonical scale (radii 0.03-0.6, full and partial arcs, clean and with Gaussian noise of
// 0.5% of the canonical diagonal, random orientations), trims and arc-length sampling.
// Every case is seeded, so a failure reproduces.
#include <Eigen/Geometry>  // Vec3d::cross, used by Curve::yDirection
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "fit/primitives/curve.h"
#include "fit/primitives/fit_circle.h"
#include "fit/primitives/fit_ellipse.h"
#include "fit/primitives/fit_line.h"
#include "fit/output/sample_curve_points.h"
#include "fit/cells/trim_curve.h"

namespace nvd::fit {
namespace {

constexpr double kPi = M_PI;
constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kNoise = 0.005 * 1.6;  // 0.5% of the canonical diagonal
double degrees(double radians) { return radians * 180.0 / kPi; }
double radians(double degrees) { return degrees * kPi / 180.0; }

Vec3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3d v;
  do v = Vec3d(g(rng), g(rng), g(rng));
  while (v.norm() < 1e-3);
  return v.normalized();
}

// A conic with a random centre in [-0.3, 0.3]^3 and a random orientation.
Curve randomConic(CurveType type, double a, double b, std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-0.3, 0.3);
  Curve c;
  c.type = type;
  c.location = Vec3d(coord(rng), coord(rng), coord(rng));
  c.direction = randomUnit(rng);
  const Vec3d any = randomUnit(rng);
  c.x_direction = (any - any.dot(c.direction) * c.direction).normalized();
  c.radius = a;
  c.minor_radius = b;
  return c;
}

// n points of the curve at parameters uniform in [t0, t0 + span], plus isotropic noise.
std::vector<Vec3d> conicPoints(const Curve& c, double t0, double span, int n, double sigma, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
  std::vector<Vec3d> points(n);
  for (auto& p : points) {
    p = curvePoint(c, t0 + span * unit(rng));
    if (sigma > 0) p += Vec3d(noise(rng), noise(rng), noise(rng));
  }
  return points;
}

// Angle between two unit axes (either sign), accurate near zero.
double axisAngle(const Vec3d& u, const Vec3d& v) { return std::atan2(u.cross(v).norm(), std::abs(u.dot(v))); }

// Angle difference modulo 2 pi, in [-pi, pi).
double angleDifference(double a, double b) {
  double d = std::fmod(a - b, kTwoPi);
  if (d < -kPi) d += kTwoPi;
  if (d >= kPi) d -= kTwoPi;
  return d;
}

// The trim [first, last] contains t (modulo 2 pi) for a conic.
bool trimContains(const Curve& c, double t, double slack = 1e-12) {
  const double offset = std::fmod(t - c.first + 4 * kTwoPi, kTwoPi);
  return offset <= c.last - c.first + slack || offset >= kTwoPi - slack;
}

// Dense brute force: the closest of `samples` curve points, refined by golden section.
double bruteForceConicDistance(const Curve& c, const Vec3d& p, int samples = 20000) {
  auto distance = [&](double t) { return (curvePoint(c, t) - p).norm(); };
  double best_t = 0, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < samples; ++i) {
    const double t = kTwoPi * i / samples;
    const double d = distance(t);
    if (d < best) best = d, best_t = t;
  }
  double lo = best_t - kTwoPi / samples, hi = best_t + kTwoPi / samples;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 100; ++i) {
    const double m1 = hi - ratio * (hi - lo), m2 = lo + ratio * (hi - lo);
    if (distance(m1) < distance(m2)) hi = m2;
    else lo = m1;
  }
  return std::min(best, distance(0.5 * (lo + hi)));
}

// ---------------------------------------------------------------- geometry

TEST(CurveGeometry, Line) {
  Curve line;
  line.type = CurveType::Line;
  line.location = Vec3d(0.1, -0.2, 0.3);
  line.direction = Vec3d(1, 2, 2).normalized();
  line.x_direction = Vec3d(2, -1, 0).normalized();
  const Vec3d p = line.location + 0.4 * line.direction + 0.25 * line.x_direction;
  EXPECT_NEAR(curveParameter(line, p), 0.4, 1e-14);
  EXPECT_NEAR(curveDistance(line, p), 0.25, 1e-14);
  EXPECT_LT((curvePoint(line, -0.7) - (line.location - 0.7 * line.direction)).norm(), 1e-15);
  line.first = -0.2;
  line.last = 0.5;
  EXPECT_NEAR(curveLength(line), 0.7, 1e-14);
  EXPECT_FALSE(line.closed());
}

TEST(CurveGeometry, CircleClosestPointAndLength) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Curve c = randomConic(CurveType::Circle, 0.05 + 0.5 * (trial % 5) / 4.0, 0.0, rng);
    for (int k = 0; k < 20; ++k) {
      const Vec3d p(coord(rng), coord(rng), coord(rng));
      const double t = curveParameter(c, p);
      EXPECT_GE(t, 0.0);
      EXPECT_LT(t, kTwoPi);
      const double d = curveDistance(c, p);
      EXPECT_NEAR((curvePoint(c, t) - p).norm(), d, 1e-12);
      EXPECT_NEAR(d, bruteForceConicDistance(c, p, 4000), 1e-10);
    }
    c.first = 0.3;
    c.last = 0.3 + kTwoPi;
    EXPECT_TRUE(c.closed());
    EXPECT_NEAR(curveLength(c), kTwoPi * c.radius, 1e-12);
    c.last = 0.3 + kPi / 2;
    EXPECT_FALSE(c.closed());
    EXPECT_NEAR(curveLength(c), kPi / 2 * c.radius, 1e-12);
    // Any t, also outside [0, 2 pi), is a point of the circle.
    EXPECT_NEAR(curveDistance(c, curvePoint(c, -7.3)), 0.0, 1e-12);
    EXPECT_NEAR(curveDistance(c, curvePoint(c, 19.1)), 0.0, 1e-12);
  }
}

// The ellipse's closest point is the true one: checked against dense sampling refined by
// golden section, for flat and round ellipses, points far, near, inside (near the centre
// and the evolute), on the axes, and off the plane.
TEST(CurveGeometry, EllipseClosestPointMatchesBruteForce) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double shapes[][2] = {{0.6, 0.3}, {0.5, 0.05}, {0.2, 0.19}, {0.3, 0.3}, {0.1, 0.01}, {0.4, 0.1}};
  double worst = 0.0;
  int checked = 0;
  for (const auto& shape : shapes) {
    const Curve c = randomConic(CurveType::Ellipse, shape[0], shape[1], rng);
    const Vec3d X = c.x_direction, Y = c.yDirection(), N = c.direction;
    std::vector<Vec3d> queries;
    for (int k = 0; k < 60; ++k) {
      const double scale = (k % 3 == 0) ? 0.2 : (k % 3 == 1) ? 1.0 : 2.0;  // inside / near / outside
      const double angle = kTwoPi * unit(rng);
      queries.push_back(c.location + scale * (shape[0] * std::cos(angle) * X + shape[1] * std::sin(angle) * Y) +
                        (k % 4 == 0 ? 0.1 * (unit(rng) - 0.5) : 0.0) * N);
    }
    // Special positions: the centre, on each axis inside and outside, just off the major axis.
    const double a = shape[0];
    for (double f : {0.0, 0.3, 0.7, 1.5}) {
      queries.push_back(c.location + f * a * X);
      queries.push_back(c.location - f * a * X);
      queries.push_back(c.location + f * shape[1] * Y);
      queries.push_back(c.location + f * a * X + 1e-9 * Y);
      queries.push_back(c.location + f * a * X + 1e-4 * Y + 0.05 * N);
    }
    for (const Vec3d& p : queries) {
      const double t = curveParameter(c, p);
      ASSERT_TRUE(std::isfinite(t));
      EXPECT_GE(t, 0.0);
      EXPECT_LT(t, kTwoPi);
      const double d = curveDistance(c, p);
      EXPECT_NEAR((curvePoint(c, t) - p).norm(), d, 1e-12);
      const double brute = bruteForceConicDistance(c, p);
      EXPECT_LE(d, brute + 1e-12);  // never worse than any sampled point
      EXPECT_NEAR(d, brute, 1e-10);
      worst = std::max(worst, std::abs(d - brute));
      ++checked;
    }
  }
  std::printf("[ellipse closest point] %d queries, max |d - brute force| = %.2e\n", checked, worst);
}

TEST(CurveGeometry, EllipseLengthMatchesNumericIntegration) {
  const double shapes[][2] = {{0.6, 0.3}, {0.5, 0.02}, {0.2, 0.2}, {0.35, 0.1}};
  const double ranges[][2] = {{0.0, kTwoPi}, {0.3, 1.9}, {-0.5, 0.5}, {5.0, 5.0 + kTwoPi}, {2.0, 7.5}};
  for (const auto& shape : shapes) {
    Curve c;
    c.type = CurveType::Ellipse;
    c.radius = shape[0];
    c.minor_radius = shape[1];
    for (const auto& range : ranges) {
      c.first = range[0];
      c.last = range[1];
      // Composite Simpson with 2e6 panels on the speed |C'(t)|.
      const int panels = 2000000;
      const double h = (c.last - c.first) / panels;
      auto speed = [&](double t) { return std::hypot(c.radius * std::sin(t), c.minor_radius * std::cos(t)); };
      double sum = speed(c.first) + speed(c.last);
      for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * speed(c.first + i * h);
      const double reference = sum * h / 3.0;
      EXPECT_NEAR(curveLength(c), reference, 1e-10 * reference) << shape[0] << " " << shape[1];
    }
    if (shape[0] == shape[1]) {
      c.first = 0;
      c.last = kTwoPi;
      EXPECT_NEAR(curveLength(c), kTwoPi * shape[0], 1e-12);
    }
  }
}

TEST(CurveGeometry, Polyline) {
  Curve c;
  c.type = CurveType::Other;
  c.samples = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(1, 2, 0)};
  EXPECT_NEAR(curveParameter(c, Vec3d(0.25, 0.3, 0)), 0.25, 1e-14);
  EXPECT_NEAR(curveParameter(c, Vec3d(1.5, 1.0, 0)), 1.5, 1e-14);
  EXPECT_NEAR(curveDistance(c, Vec3d(1.5, 1.0, 0)), 0.5, 1e-14);
  EXPECT_LT((curvePoint(c, 1.75) - Vec3d(1, 1.5, 0)).norm(), 1e-14);
  EXPECT_LT((curvePoint(c, -3.0) - c.samples.front()).norm(), 1e-14);  // clamped
  EXPECT_LT((curvePoint(c, 9.0) - c.samples.back()).norm(), 1e-14);
  c.first = 0.5;
  c.last = 1.25;
  EXPECT_NEAR(curveLength(c), 0.5 + 0.5, 1e-14);
  EXPECT_FALSE(c.closed());
}

// ---------------------------------------------------------------- fitters

TEST(FitLine, RecoversLines) {
  std::mt19937 rng(21);
  double worst_angle = 0, worst_offset = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const bool noisy = trial % 2;
    Curve truth;
    truth.type = CurveType::Line;
    truth.location = Vec3d(0.1 * trial / 40.0, -0.2, 0.3);
    truth.direction = randomUnit(rng);
    const double half_length = 0.05 + 0.5 * (trial % 5) / 4.0;
    std::uniform_real_distribution<double> along(-half_length, half_length);
    std::normal_distribution<double> noise(0.0, kNoise);
    std::vector<Vec3d> points(100);
    for (auto& p : points) {
      p = truth.location + along(rng) * truth.direction;
      if (noisy) p += Vec3d(noise(rng), noise(rng), noise(rng));
    }
    const auto line = fitLine(points);
    ASSERT_TRUE(line);
    EXPECT_NEAR(line->direction.norm(), 1.0, 1e-12);
    EXPECT_NEAR(line->x_direction.norm(), 1.0, 1e-12);
    EXPECT_NEAR(line->x_direction.dot(line->direction), 0.0, 1e-12);
    const double angle = axisAngle(line->direction, truth.direction);
    const double offset = curveDistance(*line, truth.location);
    // Noise: the direction's error is about sigma / (half_length sqrt(n / 3)).
    const double angle_tolerance = noisy ? 4.0 * kNoise / (half_length * std::sqrt(100.0 / 3.0)) : 1e-9;
    EXPECT_LT(angle, angle_tolerance) << trial;
    EXPECT_LT(offset, noisy ? 0.005 : 1e-12) << trial;
    if (noisy) worst_angle = std::max(worst_angle, angle / angle_tolerance);
    if (noisy) worst_offset = std::max(worst_offset, offset);
  }
  std::printf("[line] noisy: worst angle / tolerance %.2f, worst offset %.4f\n", worst_angle, worst_offset);
}

struct ArcCase {
  double radius;
  double span_degrees;
  bool noisy;
};

// Tolerances of the circle fit. Clean data: essentially exact. With noise sigma = 0.008 the
// information in an arc falls with its sagitta: a 30 degree arc of radius 0.3 has a sagitta
// of 0.01, barely above sigma, and a 90 degree arc of radius 0.03 one of 0.009 over a chord
// of 0.04; below a sagitta of 2 sigma the cases are only required not to produce garbage
// (nullopt, or a circle that passes as near the points as the truth). The normal's error
// scales like sigma / (r sqrt(n)) (the tilt of a plane through n points on a ring of radius
// r), times a factor that grows as the arc shortens; centre and radius errors are absolute.
struct CircleTolerance {
  bool checked;
  double centre, normal_degrees, radius;  // absolute (centre, radius) in canonical units
};

CircleTolerance circleTolerance(const ArcCase& arc, int n) {
  if (!arc.noisy) return {true, 1e-7, 1e-5, 1e-7};
  const double sagitta = arc.radius * (1.0 - std::cos(radians(std::min(arc.span_degrees, 180.0)) / 2));
  if (sagitta < 2.0 * kNoise) return {false, 0, 0, 0};
  const double tilt = degrees(kNoise / (arc.radius * std::sqrt(double(n)))) * 6.0;  // r = 0.03: 6.5 deg
  if (arc.span_degrees >= 300) return {true, 0.006, tilt, 0.004};
  if (arc.span_degrees >= 180) return {true, 0.01, 2 * tilt, 0.008};
  if (arc.span_degrees >= 90) return {true, 0.04, 10 * tilt, 0.025};
  return {true, 0.2, 40 * tilt, 0.15};
}

TEST(FitCircle, RecoversFullAndPartialArcs) {
  std::mt19937 rng(31);
  const double radii[] = {0.03, 0.1, 0.3, 0.6};
  const double spans[] = {30, 90, 180, 300, 360};
  const int n = 200, trials = 6;
  std::printf("[circle] n = %d, %d random orientations per case; max errors: centre, normal (deg), radius\n", n,
              trials);
  for (bool noisy : {false, true})
    for (double r : radii)
      for (double span : spans) {
        const ArcCase arc{r, span, noisy};
        const CircleTolerance tolerance = circleTolerance(arc, n);
        double worst_centre = 0, worst_normal = 0, worst_radius = 0;
        int missing = 0;
        for (int trial = 0; trial < trials; ++trial) {
          const Curve truth = randomConic(CurveType::Circle, r, 0, rng);
          const double t0 = kTwoPi * std::uniform_real_distribution<double>(0, 1)(rng);
          const auto points = conicPoints(truth, t0, radians(span), n, noisy ? kNoise : 0.0, rng);
          const auto circle = fitCircle(points);
          if (!circle) {
            ++missing;
            EXPECT_FALSE(tolerance.checked) << "r " << r << " span " << span << " noisy " << noisy;
            continue;
          }
          EXPECT_EQ(circle->type, CurveType::Circle);
          EXPECT_NEAR(circle->direction.norm(), 1.0, 1e-12);
          EXPECT_NEAR(circle->x_direction.norm(), 1.0, 1e-12);
          EXPECT_NEAR(circle->x_direction.dot(circle->direction), 0.0, 1e-12);
          EXPECT_TRUE(std::isfinite(circle->radius) && circle->radius > 0 && circle->radius <= 100);
          const double centre = (circle->location - truth.location).norm();
          const double normal = degrees(axisAngle(circle->direction, truth.direction));
          const double radius = std::abs(circle->radius - r);
          worst_centre = std::max(worst_centre, centre);
          worst_normal = std::max(worst_normal, normal);
          worst_radius = std::max(worst_radius, radius);
          if (tolerance.checked) {
            EXPECT_LT(centre, tolerance.centre) << "r " << r << " span " << span << " noisy " << noisy;
            EXPECT_LT(normal, tolerance.normal_degrees) << "r " << r << " span " << span << " noisy " << noisy;
            EXPECT_LT(radius, tolerance.radius) << "r " << r << " span " << span << " noisy " << noisy;
          } else {
            // Uninformative arcs: the result must at least pass near the points.
            double rms = 0;
            for (const Vec3d& p : points) rms += std::pow(curveDistance(*circle, p), 2);
            EXPECT_LT(std::sqrt(rms / n), 2.0 * kNoise);
          }
        }
        std::printf("  %s r %.2f span %3.0f: %.1e %.1e %.1e%s%s\n", noisy ? "noisy" : "clean", r, span,
                    worst_centre, worst_normal, worst_radius, tolerance.checked ? "" : "  (not checked)",
                    missing ? (" nullopt x" + std::to_string(missing)).c_str() : "");
      }
}

// Tolerances of the ellipse fit. Clean data: essentially exact, also on 90 degree arcs.
// Noisy arcs shorter than 180 degrees do not determine an ellipse's five in-plane parameters
// (an elliptic arc of 90 degrees is matched by a family of ellipses within the noise), and
// neither does a half ellipse whose minor semi-axis is within 5 sigma; those are only
// required not to produce garbage. Small ellipses get looser normal / axis-angle tolerances.
struct EllipseTolerance {
  bool checked;
  double centre, normal_degrees, axes, major_degrees;
};

EllipseTolerance ellipseTolerance(double b, double span, bool noisy) {
  if (!noisy) return {true, 1e-6, 1e-4, 1e-6, 1e-3};
  if (span < 180 || (b < 5.0 * kNoise && span < 300)) return {false, 0, 0, 0, 0};
  if (span >= 300) {
    if (b < 5.0 * kNoise) return {true, 0.006, 8.0, 0.008, 15.0};
    return {true, 0.006, b < 0.1 ? 5.0 : 2.0, 0.008, b < 0.1 ? 5.0 : 3.0};
  }
  return {true, 0.03, 6.0, 0.04, 15.0};
}

TEST(FitEllipse, RecoversEllipses) {
  std::mt19937 rng(41);
  const double shapes[][2] = {{0.6, 0.3}, {0.45, 0.15}, {0.3, 0.2}, {0.1, 0.05}, {0.05, 0.03}};
  const double spans[] = {90, 180, 300, 360};
  const int n = 300, trials = 6;
  std::printf("[ellipse] n = %d, %d orientations per case; max errors: centre, normal (deg), |a|,|b|, "
              "major axis (deg)\n", n, trials);
  for (bool noisy : {false, true})
    for (const auto& shape : shapes)
      for (double span : spans) {
        const double a = shape[0], b = shape[1];
        const EllipseTolerance tolerance = ellipseTolerance(b, span, noisy);
        double worst[4] = {0, 0, 0, 0};
        int missing = 0;
        for (int trial = 0; trial < trials; ++trial) {
          const Curve truth = randomConic(CurveType::Ellipse, a, b, rng);
          const double t0 = kTwoPi * std::uniform_real_distribution<double>(0, 1)(rng);
          const auto points = conicPoints(truth, t0, radians(span), n, noisy ? kNoise : 0.0, rng);
          const auto ellipse = fitEllipse(points);
          if (!ellipse) {
            ++missing;
            EXPECT_FALSE(tolerance.checked) << a << " " << b << " span " << span << " noisy " << noisy;
            continue;
          }
          EXPECT_EQ(ellipse->type, CurveType::Ellipse);
          EXPECT_GE(ellipse->radius, ellipse->minor_radius);
          EXPECT_NEAR(ellipse->direction.norm(), 1.0, 1e-12);
          EXPECT_NEAR(ellipse->x_direction.norm(), 1.0, 1e-12);
          EXPECT_NEAR(ellipse->x_direction.dot(ellipse->direction), 0.0, 1e-12);
          const double errors[4] = {
              (ellipse->location - truth.location).norm(), degrees(axisAngle(ellipse->direction, truth.direction)),
              std::max(std::abs(ellipse->radius - a), std::abs(ellipse->minor_radius - b)),
              degrees(axisAngle(ellipse->x_direction, truth.x_direction))};
          for (int k = 0; k < 4; ++k) worst[k] = std::max(worst[k], errors[k]);
          if (tolerance.checked) {
            EXPECT_LT(errors[0], tolerance.centre) << a << " " << b << " span " << span << " noisy " << noisy;
            EXPECT_LT(errors[1], tolerance.normal_degrees) << a << " " << b << " span " << span << " noisy " << noisy;
            EXPECT_LT(errors[2], tolerance.axes) << a << " " << b << " span " << span << " noisy " << noisy;
            EXPECT_LT(errors[3], tolerance.major_degrees) << a << " " << b << " span " << span << " noisy " << noisy;
          } else {
            double rms = 0;
            for (const Vec3d& p : points) rms += std::pow(curveDistance(*ellipse, p), 2);
            EXPECT_LT(std::sqrt(rms / n), 2.0 * kNoise);
          }
        }
        std::printf("  %s %.2f x %.2f span %3.0f: %.1e %.1e %.1e %.1e%s%s\n", noisy ? "noisy" : "clean", a, b, span,
                    worst[0], worst[1], worst[2], worst[3], tolerance.checked ? "" : "  (not checked)",
                    missing ? (" nullopt x" + std::to_string(missing)).c_str() : "");
      }
}

// A circle is an ellipse with equal axes: the ellipse fit recovers it (any major axis).
TEST(FitEllipse, CircleInputGivesEqualAxes) {
  std::mt19937 rng(42);
  const Curve truth = randomConic(CurveType::Circle, 0.25, 0, rng);
  const auto points = conicPoints(truth, 0, kTwoPi, 300, 0.0, rng);
  const auto ellipse = fitEllipse(points);
  ASSERT_TRUE(ellipse);
  EXPECT_NEAR(ellipse->radius, 0.25, 1e-7);
  EXPECT_NEAR(ellipse->minor_radius, 0.25, 1e-7);
  EXPECT_LT((ellipse->location - truth.location).norm(), 1e-7);
}

TEST(Fitters, DegenerateInputsGiveNullopt) {
  std::mt19937 rng(51);
  const Vec3d p(0.1, 0.2, 0.3);
  const std::vector<Vec3d> coincident(50, p);
  EXPECT_FALSE(fitLine(coincident));
  EXPECT_FALSE(fitCircle(coincident));
  EXPECT_FALSE(fitEllipse(coincident));
  // Too few points.
  const Curve circle = randomConic(CurveType::Circle, 0.3, 0, rng);
  const auto on_circle = conicPoints(circle, 0, kTwoPi, 50, 0.0, rng);
  EXPECT_FALSE(fitLine(std::vector<Vec3d>(on_circle.begin(), on_circle.begin() + 2)));
  EXPECT_TRUE(fitLine(std::vector<Vec3d>(on_circle.begin(), on_circle.begin() + 3)));
  EXPECT_FALSE(fitCircle(std::vector<Vec3d>(on_circle.begin(), on_circle.begin() + 4)));
  EXPECT_TRUE(fitCircle(std::vector<Vec3d>(on_circle.begin(), on_circle.begin() + 5)));
  EXPECT_FALSE(fitEllipse(std::vector<Vec3d>(on_circle.begin(), on_circle.begin() + 7)));
  EXPECT_TRUE(fitEllipse(std::vector<Vec3d>(on_circle.begin(), on_circle.begin() + 8)));
  EXPECT_FALSE(fitLine({}));
  EXPECT_FALSE(fitCircle({}));
  EXPECT_FALSE(fitEllipse({}));
  // Collinear points: a line, but no circle or ellipse.
  std::vector<Vec3d> collinear;
  for (int i = 0; i < 40; ++i) collinear.push_back(p + (i / 40.0) * Vec3d(0.3, -0.2, 0.5));
  EXPECT_TRUE(fitLine(collinear));
  EXPECT_FALSE(fitCircle(collinear));
  EXPECT_FALSE(fitEllipse(collinear));
  // Nearly straight: an arc of radius 1000 is "absurd" in the canonical frame.
  Curve huge = randomConic(CurveType::Circle, 1000.0, 0, rng);
  const auto nearly_straight = conicPoints(huge, 0, 0.5 / 1000.0, 50, 0.0, rng);
  EXPECT_FALSE(fitCircle(nearly_straight));
  EXPECT_FALSE(fitEllipse(nearly_straight));
  // Non-finite input.
  std::vector<Vec3d> with_nan = on_circle;
  with_nan[7].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fitLine(with_nan));
  EXPECT_FALSE(fitCircle(with_nan));
  EXPECT_FALSE(fitEllipse(with_nan));
  with_nan[7].x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(fitLine(with_nan));
  EXPECT_FALSE(fitCircle(with_nan));
  EXPECT_FALSE(fitEllipse(with_nan));
  // Random scatter in a cube: whatever comes back is finite and within bounds.
  std::uniform_real_distribution<double> coord(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec3d> scatter(30);
    for (auto& q : scatter) q = Vec3d(coord(rng), coord(rng), coord(rng));
    for (const auto& fitted : {fitLine(scatter), fitCircle(scatter), fitEllipse(scatter)}) {
      if (!fitted) continue;
      EXPECT_TRUE(fitted->location.allFinite());
      EXPECT_TRUE(std::isfinite(fitted->radius) && fitted->radius <= 100);
      EXPECT_TRUE(std::isfinite(fitted->minor_radius));
    }
  }
}

// ---------------------------------------------------------------- trims

TEST(TrimCurve, ArcsOfTheTrueCircle) {
  std::mt19937 rng(61);
  Curve c = randomConic(CurveType::Circle, 0.2, 0, rng);
  // A 90 degree arc from 100 to 190 degrees.
  auto points = conicPoints(c, radians(100), radians(90), 200, 0.0, rng);
  points.push_back(curvePoint(c, radians(100)));
  points.push_back(curvePoint(c, radians(190)));
  trimCurveToPoints(c, points);
  EXPECT_NEAR(degrees(c.first), 100, 1e-9);
  EXPECT_NEAR(degrees(c.last), 190, 1e-9);
  EXPECT_FALSE(c.closed());
  // Wrap-around: from 300 degrees through 0 to 60.
  points = conicPoints(c, radians(300), radians(120), 200, 0.0, rng);
  points.push_back(curvePoint(c, radians(300)));
  points.push_back(curvePoint(c, radians(420)));
  trimCurveToPoints(c, points);
  EXPECT_NEAR(degrees(c.first), 300, 1e-9);
  EXPECT_NEAR(degrees(c.last), 420, 1e-9);
  EXPECT_TRUE(trimContains(c, 0.0));
  EXPECT_FALSE(trimContains(c, radians(180)));
  EXPECT_NEAR(curveLength(c), radians(120) * 0.2, 1e-12);
  // Full circle, and the closing threshold: 300 degrees stays an arc, gaps below it close.
  trimCurveToPoints(c, conicPoints(c, 1.0, kTwoPi, 400, 0.0, rng));
  EXPECT_TRUE(c.closed());
  EXPECT_NEAR(c.first, 0.0, 0.0);
  EXPECT_NEAR(c.last, kTwoPi, 0.0);
  points = conicPoints(c, 1.0, radians(300), 400, 0.0, rng);
  points.push_back(curvePoint(c, 1.0));
  points.push_back(curvePoint(c, 1.0 + radians(300)));
  trimCurveToPoints(c, points);
  EXPECT_FALSE(c.closed());
  EXPECT_NEAR(degrees(c.last - c.first), 300, 1e-9);
  EXPECT_NEAR(c.first, 1.0, 1e-12);
  trimCurveToPoints(c, conicPoints(c, 1.0, radians(345), 400, 0.0, rng));  // 15 degree gap
  EXPECT_TRUE(c.closed());
  trimCurveToPoints(c, conicPoints(c, 1.0, radians(345), 400, 0.0, rng), radians(10));
  EXPECT_FALSE(c.closed());
  // Ellipses trim the same way, on their own parameter.
  Curve e = randomConic(CurveType::Ellipse, 0.3, 0.1, rng);
  points = conicPoints(e, radians(-40), radians(80), 200, 0.0, rng);
  points.push_back(curvePoint(e, radians(-40)));
  points.push_back(curvePoint(e, radians(40)));
  trimCurveToPoints(e, points);
  EXPECT_NEAR(degrees(e.first), 320, 1e-7);
  EXPECT_NEAR(degrees(e.last), 400, 1e-7);
}

// Fit, then trim: a noisy 90 degree arc gets ~90 degrees, with the true ends at its ends.
TEST(TrimCurve, FittedArcs) {
  std::mt19937 rng(62);
  for (int trial = 0; trial < 10; ++trial) {
    const Curve truth = randomConic(CurveType::Circle, 0.3, 0, rng);
    const double t0 = trial * 0.7;  // some arcs cross t = 0 of the fitted frame
    auto points = conicPoints(truth, t0, kPi / 2, 300, kNoise, rng);
    auto circle = fitCircle(points);
    ASSERT_TRUE(circle);
    trimCurveToPoints(*circle, points);
    EXPECT_GT(circle->last, circle->first);
    EXPECT_LE(circle->last - circle->first, kTwoPi);
    EXPECT_FALSE(circle->closed());
    EXPECT_NEAR(degrees(circle->last - circle->first), 90, 6.0) << trial;
    // The ends of the trim are the ends of the true arc (within the noise, as angles).
    const Vec3d start = curvePoint(truth, t0), end = curvePoint(truth, t0 + kPi / 2);
    const Vec3d mid = curvePoint(truth, t0 + kPi / 4);
    const double a_start = curveParameter(*circle, start), a_end = curveParameter(*circle, end);
    const bool same_sense = std::abs(angleDifference(curveParameter(*circle, mid), a_start + kPi / 4)) < 0.3;
    const double fitted_start = same_sense ? circle->first : circle->last;
    const double fitted_end = same_sense ? circle->last : circle->first;
    EXPECT_LT(degrees(std::abs(angleDifference(fitted_start, a_start))), 4.0) << trial;
    EXPECT_LT(degrees(std::abs(angleDifference(fitted_end, a_end))), 4.0) << trial;
    EXPECT_TRUE(trimContains(*circle, curveParameter(*circle, mid)));
    EXPECT_FALSE(trimContains(*circle, curveParameter(*circle, curvePoint(truth, t0 + kPi))));
  }
  // A full noisy circle is closed.
  const Curve truth = randomConic(CurveType::Circle, 0.1, 0, rng);
  auto points = conicPoints(truth, 0, kTwoPi, 300, kNoise, rng);
  auto circle = fitCircle(points);
  ASSERT_TRUE(circle);
  trimCurveToPoints(*circle, points);
  EXPECT_TRUE(circle->closed());
}

TEST(TrimCurve, Lines) {
  Curve line;
  line.type = CurveType::Line;
  line.location = Vec3d(0.2, 0.1, 0);
  line.direction = Vec3d(0, 0.6, 0.8);
  std::vector<Vec3d> points;
  for (double t : {0.3, -0.25, 0.1, 0.45, 0.0})
    points.push_back(line.location + t * line.direction + Vec3d(0.01, 0, 0));
  trimCurveToPoints(line, points);
  EXPECT_NEAR(line.first, -0.25, 1e-14);
  EXPECT_NEAR(line.last, 0.45, 1e-14);
  EXPECT_NEAR(curveLength(line), 0.7, 1e-14);
  // A fitted line trims to its points' extent.
  std::mt19937 rng(63);
  std::vector<Vec3d> segment;
  std::uniform_real_distribution<double> along(0, 1);
  for (int i = 0; i < 100; ++i) segment.push_back(Vec3d(-0.4, 0.1, 0.2) + along(rng) * Vec3d(0.5, 0.3, -0.1));
  segment.push_back(Vec3d(-0.4, 0.1, 0.2));
  segment.push_back(Vec3d(0.1, 0.4, 0.1));
  auto fitted = fitLine(segment);
  ASSERT_TRUE(fitted);
  trimCurveToPoints(*fitted, segment);
  EXPECT_NEAR(curveLength(*fitted), Vec3d(0.5, 0.3, -0.1).norm(), 1e-12);
}

// ---------------------------------------------------------------- sampling

TEST(SampleCurve, CountsAndSamplesOnTheTrimmedCurve) {
  std::mt19937 rng(71);
  std::vector<Curve> curves;
  Curve line;
  line.type = CurveType::Line;
  line.location = Vec3d(0.1, 0, 0);
  line.direction = Vec3d(0, 0, 1);
  line.first = -0.2;
  line.last = 0.3337;
  curves.push_back(line);
  Curve circle = randomConic(CurveType::Circle, 0.2, 0, rng);
  circle.first = radians(300);
  circle.last = radians(420);  // across t = 0
  curves.push_back(circle);
  Curve ellipse = randomConic(CurveType::Ellipse, 0.5, 0.05, rng);
  ellipse.first = 0;
  ellipse.last = kTwoPi;
  curves.push_back(ellipse);
  Curve arc = ellipse;
  arc.first = 2.0;
  arc.last = 4.0;
  curves.push_back(arc);
  Curve polyline;
  polyline.type = CurveType::Other;
  polyline.samples = {Vec3d(0, 0, 0), Vec3d(0.1, 0, 0), Vec3d(0.1, 0.3, 0), Vec3d(0.1, 0.3, 0.05)};
  polyline.first = 0.5;
  polyline.last = 2.5;
  curves.push_back(polyline);
  for (const Curve& c : curves) {
    const double length = curveLength(c);
    const auto samples = sampleCurve(c, 1000.0, rng);
    EXPECT_EQ(samples.size(), size_t(std::ceil(1000.0 * length))) << curveTypeName(c.type);
    for (const Vec3d& p : samples) {
      EXPECT_LT(curveDistance(c, p), 1e-12);
      const double t = curveParameter(c, p);
      if (c.type == CurveType::Circle || c.type == CurveType::Ellipse)
        EXPECT_TRUE(trimContains(c, t, 1e-9));
      else
        EXPECT_TRUE(t >= c.first - 1e-9 && t <= c.last + 1e-9);
    }
  }
  // At least one sample, also for a zero-length curve.
  Curve point_like = line;
  point_like.last = point_like.first;
  EXPECT_EQ(sampleCurve(point_like, 1000.0, rng).size(), 1u);
  line.last = line.first + 1e-6;
  EXPECT_EQ(sampleCurve(line, 1000.0, rng).size(), 1u);
}

// Uniform in arc length, not in t: on a flat ellipse, equal-length tenths of the curve get
// equal shares (sampling uniform in t would put ~5x too few points near the major vertices).
TEST(SampleCurve, UniformByArcLength) {
  std::mt19937 rng(72);
  Curve e = randomConic(CurveType::Ellipse, 0.5, 0.05, rng);
  e.first = 0;
  e.last = kTwoPi;
  const double total = curveLength(e);
  const auto samples = sampleCurve(e, 20000.0, rng);  // ~42k points
  const int bins = 10;
  std::vector<int> count(bins, 0);
  for (const Vec3d& p : samples) {
    Curve prefix = e;
    prefix.last = curveParameter(e, p);
    count[std::min(bins - 1, int(bins * curveLength(prefix) / total))]++;
  }
  const double expected = double(samples.size()) / bins;
  for (int k = 0; k < bins; ++k) EXPECT_NEAR(count[k], expected, 5.0 * std::sqrt(expected)) << k;
}

// ---------------------------------------------------------------- timing (reported only)

TEST(Fitters, Timing) {
  std::mt19937 rng(81);
  const int n = 300, repeats = 20;
  auto time = [&](auto&& fit) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) EXPECT_TRUE(fit());
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / repeats;
  };
  for (double span : {90.0, 180.0, 300.0, 360.0}) {
    const Curve c = randomConic(CurveType::Circle, 0.2, 0, rng);
    const Curve e = randomConic(CurveType::Ellipse, 0.3, 0.15, rng);
    const auto circle_points = conicPoints(c, 0.5, radians(span), n, kNoise, rng);
    const auto ellipse_points = conicPoints(e, 0.5, radians(span), n, kNoise, rng);
    const double line_ms = time([&] { return fitLine(circle_points).has_value(); });
    const double circle_ms = time([&] { return fitCircle(circle_points).has_value(); });
    const double ellipse_ms = time([&] { return fitEllipse(ellipse_points).has_value(); });
    std::printf("[timing] %d noisy points, span %3.0f: fitLine %.3f ms, fitCircle %.3f ms, fitEllipse %.3f ms\n", n,
                span, line_ms, circle_ms, ellipse_ms);
  }
}

}  // namespace
}  // namespace nvd::fit
