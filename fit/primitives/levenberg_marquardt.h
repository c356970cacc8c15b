#pragma once
// Levenberg-Marquardt for small nonlinear least squares, the one refinement every fitter
// uses: minimise F(x) = sum_i r_i(x)^2 over a parameter vector x of a few entries.
// Each step solves (J^T J + lambda diag(J^T J)) dx = -J^T r with a forward-difference
// Jacobian (the residuals are distances, cheap next to the solve), accepts dx when F drops
// (lambda /= 4) and rejects it otherwise (lambda *= 4). Stops when a step changes F by
// less than `relative_tolerance` of F, when F reaches 0, when a step is below
// `step_tolerance` relative to |x| (rejections at the minimum, where rounding stops F from
// dropping, would otherwise go on until lambda overflows), or after `max_iterations`
// accepted or rejected steps.
// Parameters that must stay normalised (axes) are the caller's business: pass an update map
// that re-normalises, or parametrise by angles.
#include <Eigen/Dense>
#include <cmath>
#include <functional>

namespace nvd::fit {

struct LmOptions {
  int max_iterations = 100;
  double relative_tolerance = 1e-10;
  double initial_lambda = 1e-3;
  double step_tolerance = 1e-12;
};

struct LmResult {
  double initial_cost = 0, cost = 0;  // sum of squared residuals
  int iterations = 0;
  bool improved = false;
};

// residuals(x, r): fills r (size `residual_count`) for parameters x. Non-finite residuals
// make a step rejected.
using ResidualFunction = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r)>;

inline LmResult levenbergMarquardt(const ResidualFunction& residuals, Eigen::VectorXd& x, int residual_count,
                                   const LmOptions& options = {}) {
  const int n = int(x.size());
  Eigen::VectorXd r(residual_count), r_trial(residual_count), r_step(residual_count);
  residuals(x, r);
  LmResult result;
  result.initial_cost = result.cost = r.squaredNorm();
  if (!std::isfinite(result.cost)) return result;
  Eigen::MatrixXd jacobian(residual_count, n);
  double lambda = options.initial_lambda;
  bool need_jacobian = true;
  Eigen::MatrixXd normal(n, n);
  Eigen::VectorXd gradient(n);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    result.iterations = iteration + 1;
    if (need_jacobian) {
      for (int j = 0; j < n; ++j) {
        const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
        Eigen::VectorXd xh = x;
        xh[j] += h;
        residuals(xh, r_step);
        jacobian.col(j) = (r_step - r) / h;
      }
      normal = jacobian.transpose() * jacobian;
      gradient = jacobian.transpose() * r;
      need_jacobian = false;
    }
    Eigen::MatrixXd damped = normal;
    for (int j = 0; j < n; ++j) damped(j, j) += lambda * std::max(normal(j, j), 1e-12);
    const Eigen::VectorXd dx = damped.ldlt().solve(-gradient);
    if (!dx.allFinite()) break;
    if (dx.norm() <= options.step_tolerance * (x.norm() + options.step_tolerance)) break;
    const Eigen::VectorXd x_trial = x + dx;
    residuals(x_trial, r_trial);
    const double cost_trial = r_trial.squaredNorm();
    if (std::isfinite(cost_trial) && cost_trial < result.cost) {
      const double drop = result.cost - cost_trial;
      x = x_trial;
      r = r_trial;
      result.cost = cost_trial;
      result.improved = true;
      lambda = std::max(lambda / 4, 1e-12);
      need_jacobian = true;
      if (cost_trial == 0 || drop <= options.relative_tolerance * cost_trial) break;
    } else {
      lambda *= 4;
      if (lambda > 1e12) break;
    }
  }
  return result;
}

}  // namespace nvd::fit
