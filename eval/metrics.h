#pragma once
// Per-shape metrics of the reference evaluation (notes §6), with two documented fixes
// (eval/README.md): a category whose ground truth is empty is excluded (nullopt) instead of
// scoring 0 (CD) or 0.2 (F1), and FE/EV F1 are excluded when the ground truth has no such
// links.
//
// Detection, per category: Hungarian matching on the cost matrix of chamfer.h (vertices by
// distance, curves/surfaces by half the pair CD); for t in kThresholds, TP(t) = matched pairs
// with cost < t, P = TP/(Np+1e-6), R = TP/(Ng+1e-6), F1 = 2PR/(P+R+1e-6); P, R and F1 are the
// means over the thresholds. An empty prediction scores 0 (and CD 1).
// Topology: a predicted FE pair (s,c) is true iff s and c are both matched (at any cost) and
// (match(s), match(c)) is a ground-truth FE pair; P = true/(|FE_pred|+1e-6),
// R = true/(|FE_gt|+1e-6), F1 as above. EV likewise with curve and vertex matches.
// good/total (paper Table 3, not computed by the reference code): n_good = matched pairs
// with cost < 0.01, out of n_pred.
#include <optional>
#include <vector>

#include "eval/evaluation_layout.h"

namespace nvd::eval {

inline constexpr double kThresholds[] = {0.005, 0.01, 0.02, 0.05, 0.1};
inline constexpr double kGoodThreshold = 0.01;
inline constexpr double kGuard = 1e-6;  // the reference's division guards, kept for parity

struct CategoryMetrics {
  std::optional<double> chamfer, precision, recall, f1;  // nullopt: no ground truth
  int n_pred = 0, n_gt = 0, n_good = 0;
  std::vector<int> match;             // per predicted primitive: matched GT index or -1
  std::vector<double> matched_cost;   // per predicted primitive: cost of its match, or NaN
};

struct TopologyMetrics {
  std::optional<double> precision, recall, f1;  // nullopt: no ground-truth links
};

struct ShapeMetrics {
  CategoryMetrics vertices, curves, surfaces;
  TopologyMetrics fe, ev;
};

struct EvaluationOptions {
  // Solve the matching on int(1e4 * cost) like the reference instead of the double costs.
  bool reference_integer_costs = false;
};

// Empty curves and surfaces are removed from both sides first (removeEmptyPrimitives).
ShapeMetrics evaluateShape(const EvaluationLayout& predicted, const EvaluationLayout& truth,
                           const EvaluationOptions& options = {});

}  // namespace nvd::eval
