#pragma once
// The two parameter sets of the paper's RANSAC rows (split-and-fit.tex, Sec. 5, "RANSAC
// Default" and "RANSAC Tuned"), for CGAL 5.5 Efficient RANSAC run in the canonical frame
// (bbox diagonal 1.6):
//   default  CGAL's own defaults: epsilon and cluster_epsilon 1% of the bbox diagonal,
//            min_points 1% of the input, normal_threshold 0.9, probability 0.01 (the value
//            the 5.5 code uses; its doc comment says 0.05)
//   tuned    epsilon 0.001, probability 0.001, min_points 0.5%, normal_threshold 0.9, and
//            cluster_epsilon = 3x the mean distance to the 6 nearest neighbours (the paper
//            does not give it; below ~1x spacing CGAL finds no connected shape at all)
#include <cstddef>
#include <string>

namespace nvd::ransac {

struct RansacSettings {
  std::string name;
  double probability = 0.01;
  double min_points_fraction = 0.01;
  double normal_threshold = 0.9;
  // Absolute canonical-frame distances when > 0; otherwise a fraction of the bbox diagonal.
  double epsilon = -1.0;
  double epsilon_diagonal_fraction = 0.01;
  double cluster_epsilon_spacing_factor = -1.0;  // > 0: that multiple of the mean spacing
  double cluster_epsilon_diagonal_fraction = 0.01;
};

// "default" or "tuned"; anything else throws nvd::Error.
RansacSettings ransacSettingsByName(const std::string& name);

// The values handed to CGAL for one input.
struct ResolvedParameters {
  double probability = 0.0;
  size_t min_points = 0;
  double epsilon = 0.0;
  double normal_threshold = 0.0;
  double cluster_epsilon = 0.0;
};

ResolvedParameters resolveParameters(const RansacSettings& settings, size_t point_count, double bbox_diagonal,
                                     double mean_spacing);

}  // namespace nvd::ransac
