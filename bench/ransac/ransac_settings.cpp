#include "bench/ransac/ransac_settings.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace nvd::ransac {

RansacSettings ransacSettingsByName(const std::string& name) {
  RansacSettings s;
  s.name = name;
  if (name == "default") return s;
  if (name == "tuned") {
    s.probability = 0.001;
    s.min_points_fraction = 0.005;
    s.epsilon = 0.001;
    s.cluster_epsilon_spacing_factor = 3.0;
    return s;
  }
  throw Error("--params " + name + ": unknown parameter set (use default or tuned)");
}

ResolvedParameters resolveParameters(const RansacSettings& s, size_t point_count, double bbox_diagonal,
                                     double mean_spacing) {
  ResolvedParameters p;
  p.probability = s.probability;
  p.normal_threshold = s.normal_threshold;
  // CGAL rounds 1% down (size_t) and clamps to at least 10 points; do the same for both sets.
  p.min_points = std::max<size_t>(10, size_t(s.min_points_fraction * double(point_count)));
  p.epsilon = s.epsilon > 0 ? s.epsilon : s.epsilon_diagonal_fraction * bbox_diagonal;
  p.cluster_epsilon = s.cluster_epsilon_spacing_factor > 0 ? s.cluster_epsilon_spacing_factor * mean_spacing
                                                           : s.cluster_epsilon_diagonal_fraction * bbox_diagonal;
  return p;
}

}  // namespace nvd::ransac
