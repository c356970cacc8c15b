// A diverged refinement scores infinity so that a caller's best-of-candidates keeps its
// other candidates instead of a NaN.
#include "fit/primitives/axial_refinement.h"

#include <limits>

namespace nvd::fit {

double refineMeanSquared(const ResidualFunction& residuals, Eigen::VectorXd& params, size_t residual_count,
                         int max_iterations) {
  LmOptions options;
  options.max_iterations = max_iterations;
  options.relative_tolerance = 1e-9;
  const LmResult lm = levenbergMarquardt(residuals, params, int(residual_count), options);
  if (!params.allFinite() || !std::isfinite(lm.cost)) return std::numeric_limits<double>::infinity();
  return lm.cost / double(residual_count);
}

}  // namespace nvd::fit
