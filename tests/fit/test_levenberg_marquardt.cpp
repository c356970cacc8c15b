// Levenberg-Marquardt on small problems with known answers: an exponential decay (a
// curved valley far from the start), a circle (the geometric residuals the fitters use),
// an exact zero-residual fit (must stop early, not spin until lambda overflows), and
// non-finite residuals (must be rejected, never accepted).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fit/primitives/levenberg_marquardt.h"

namespace nvd::fit {
namespace {

TEST(LevenbergMarquardt, FitsAnExponentialFromAFarStart) {
  // y = 2.5 exp(-1.3 t) + noise, fitted from (a, b) = (1, 0).
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> t, y;
  for (int i = 0; i < 50; ++i) {
    t.push_back(0.1 * i);
    y.push_back(2.5 * std::exp(-1.3 * t.back()) + noise(rng));
  }
  const auto residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    for (size_t i = 0; i < t.size(); ++i) r[Eigen::Index(i)] = x[0] * std::exp(x[1] * t[i]) - y[i];
  };
  Eigen::VectorXd x(2);
  x << 1.0, 0.0;
  const LmResult result = levenbergMarquardt(residuals, x, int(t.size()));
  EXPECT_TRUE(result.improved);
  EXPECT_LT(result.cost, result.initial_cost);
  EXPECT_NEAR(x[0], 2.5, 0.03);
  EXPECT_NEAR(x[1], -1.3, 0.03);
  // At the minimum the residual is the noise: 50 * 0.01^2 = 0.005.
  EXPECT_LT(result.cost, 0.01);
}

TEST(LevenbergMarquardt, FitsACircleGeometrically) {
  // Points on a 100-degree arc of the circle centre (0.3, -0.2), radius 0.7.
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 40; ++i) {
    const double angle = 0.2 + 100.0 * M_PI / 180.0 * i / 39.0;
    points.emplace_back(0.3 + 0.7 * std::cos(angle), -0.2 + 0.7 * std::sin(angle));
  }
  const auto residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    for (size_t i = 0; i < points.size(); ++i)
      r[Eigen::Index(i)] = (points[i] - Eigen::Vector2d(x[0], x[1])).norm() - x[2];
  };
  Eigen::VectorXd x(3);
  x << 0.0, 0.0, 0.3;
  const LmResult result = levenbergMarquardt(residuals, x, int(points.size()));
  EXPECT_NEAR(x[0], 0.3, 1e-7);
  EXPECT_NEAR(x[1], -0.2, 1e-7);
  EXPECT_NEAR(x[2], 0.7, 1e-7);
  EXPECT_LT(result.cost, 1e-12);
}

TEST(LevenbergMarquardt, StopsEarlyOnAnExactFit) {
  // Linear residuals with an exact solution. Each step, damped by lambda = 1e-3 and then a
  // quarter of that, shrinks the error about a thousandfold, so a few steps reach it (5
  // measured), not max_iterations; each step costs one trial and two Jacobian columns.
  int evaluations = 0;
  const auto residuals = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    ++evaluations;
    r[0] = x[0] - 1.0;
    r[1] = x[1] + 2.0;
    r[2] = x[0] + x[1] + 1.0;
  };
  Eigen::VectorXd x(2);
  x << 5.0, 5.0;
  LmOptions options;
  options.max_iterations = 200;
  const LmResult result = levenbergMarquardt(residuals, x, 3, options);
  EXPECT_NEAR(x[0], 1.0, 1e-6);
  EXPECT_NEAR(x[1], -2.0, 1e-6);
  EXPECT_LT(result.cost, 1e-12);
  EXPECT_LE(result.iterations, 6);
  EXPECT_LE(evaluations, 1 + 3 * 6);
}

TEST(LevenbergMarquardt, RejectsNonFiniteResidualsAndNeverWorsens) {
  // sqrt(x) is NaN for x < 0: minimise (sqrt(x) - 0)^2 + (x - (-1))^2 / 10 from x = 2; the
  // unconstrained quadratic would pull x negative. Every accepted step lowers the cost. The
  // cost x + (x + 1)^2 / 10 rises for every x >= 0, so the answer is the edge x = 0, cost 0.1,
  // approached from above by steps whose overshoots into x < 0 are rejected (measured: x
  // 4e-12, cost 0.1 + 5e-12).
  const auto residuals = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    r[0] = std::sqrt(x[0]);
    r[1] = (x[0] + 1.0) / std::sqrt(10.0);
  };
  Eigen::VectorXd x(1);
  x << 2.0;
  const LmResult result = levenbergMarquardt(residuals, x, 2);
  EXPECT_TRUE(std::isfinite(result.cost));
  EXPECT_TRUE(x.allFinite());
  EXPECT_GE(x[0], 0.0);
  EXPECT_LT(x[0], 1e-9);
  EXPECT_NEAR(result.initial_cost, 2.9, 1e-12);
  EXPECT_NEAR(result.cost, 0.1, 1e-9);
  EXPECT_TRUE(result.improved);
}

TEST(LevenbergMarquardt, LeavesANonFiniteStartAlone) {
  const auto residuals = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) { r[0] = std::log(x[0]); };
  Eigen::VectorXd x(1);
  x << -1.0;
  const LmResult result = levenbergMarquardt(residuals, x, 1);
  EXPECT_FALSE(result.improved);
  EXPECT_EQ(x[0], -1.0);
}

}  // namespace
}  // namespace nvd::fit
