#include "eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "eval/hungarian.h"

namespace nvd::eval {

namespace {

double guardedF1(double p, double r) { return 2.0 * p * r / (p + r + kGuard); }

CategoryMetrics scoreCategory(const std::vector<Vec3f>& predicted_pool, const std::vector<Vec3f>& truth_pool,
                              const std::vector<std::vector<double>>& costs, int n_pred, int n_gt,
                              const EvaluationOptions& options) {
  CategoryMetrics m;
  m.n_pred = n_pred;
  m.n_gt = n_gt;
  m.match.assign(n_pred, -1);
  m.matched_cost.assign(n_pred, std::numeric_limits<double>::quiet_NaN());
  m.chamfer = chamferDistance(predicted_pool, truth_pool);
  if (n_pred > 0 && n_gt > 0) {
    m.match = solveAssignment(options.reference_integer_costs ? truncatedReferenceCosts(costs) : costs);
    for (int i = 0; i < n_pred; ++i)
      if (m.match[i] >= 0) {
        m.matched_cost[i] = costs[i][m.match[i]];
        if (m.matched_cost[i] < kGoodThreshold) ++m.n_good;
      }
  }
  if (n_gt == 0) return m;  // excluded: precision/recall/F1 stay nullopt
  double p_sum = 0.0, r_sum = 0.0, f_sum = 0.0;
  for (double t : kThresholds) {
    int true_positives = 0;
    for (int i = 0; i < n_pred; ++i)
      if (m.match[i] >= 0 && m.matched_cost[i] < t) ++true_positives;
    const double p = true_positives / (n_pred + kGuard);
    const double r = true_positives / (n_gt + kGuard);
    p_sum += p;
    r_sum += r;
    f_sum += guardedF1(p, r);
  }
  const double count = double(std::size(kThresholds));
  m.precision = p_sum / count;
  m.recall = r_sum / count;
  m.f1 = f_sum / count;
  return m;
}

TopologyMetrics scoreLinks(const IndexPairs& predicted, const IndexPairs& truth, const std::vector<int>& first_match,
                           const std::vector<int>& second_match) {
  TopologyMetrics m;
  if (truth.empty()) return m;
  int true_links = 0;
  for (auto [a, b] : predicted) {
    const int ga = first_match[a], gb = second_match[b];
    if (ga >= 0 && gb >= 0 && std::binary_search(truth.begin(), truth.end(), std::make_pair(ga, gb))) ++true_links;
  }
  const double p = true_links / (predicted.size() + kGuard);
  const double r = true_links / (truth.size() + kGuard);
  m.precision = p;
  m.recall = r;
  m.f1 = guardedF1(p, r);
  return m;
}

}  // namespace

ShapeMetrics evaluateShape(const EvaluationLayout& predicted_raw, const EvaluationLayout& truth_raw,
                           const EvaluationOptions& options) {
  const EvaluationLayout predicted = removeEmptyPrimitives(predicted_raw);
  const EvaluationLayout truth = removeEmptyPrimitives(truth_raw);
  ShapeMetrics out;
  out.vertices = scoreCategory(predicted.vertices, truth.vertices, vertexCostMatrix(predicted.vertices, truth.vertices),
                               int(predicted.vertices.size()), int(truth.vertices.size()), options);
  auto scoreGroups = [&](const PointGroups& p, const PointGroups& g) {
    const bool both = !p.empty() && !g.empty();
    return scoreCategory(pooledPoints(p), pooledPoints(g), both ? primitiveCostMatrix(p, g) : std::vector<std::vector<double>>{},
                         int(p.size()), int(g.size()), options);
  };
  out.curves = scoreGroups(predicted.curves, truth.curves);
  out.surfaces = scoreGroups(predicted.surfaces, truth.surfaces);
  out.fe = scoreLinks(predicted.fe, truth.fe, out.surfaces.match, out.curves.match);
  out.ev = scoreLinks(predicted.ev, truth.ev, out.curves.match, out.vertices.match);
  return out;
}

}  // namespace nvd::eval
