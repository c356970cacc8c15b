#include "eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "eval/hungarian.h"
#include "eval/primitive_matching.h"

namespace nvd::eval {

namespace {

double guardedF1(double p, double r) { return 2.0 * p * r / (p + r + kGuard); }

// `match` and `matched_cost` are per predicted element (see CategoryMetrics).
CategoryMetrics scoreCategory(const std::vector<Vec3f>& predicted_pool, const std::vector<Vec3f>& truth_pool,
                              std::vector<int> match, std::vector<double> matched_cost, int n_pred, int n_gt) {
  CategoryMetrics m;
  m.n_pred = n_pred;
  m.n_gt = n_gt;
  m.match = std::move(match);
  m.matched_cost = std::move(matched_cost);
  m.match.resize(n_pred, -1);
  m.matched_cost.resize(n_pred, std::numeric_limits<double>::quiet_NaN());
  m.chamfer = chamferDistance(predicted_pool, truth_pool);
  for (int i = 0; i < n_pred; ++i)
    if (m.match[i] >= 0 && m.matched_cost[i] < kGoodThreshold) ++m.n_good;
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
  std::vector<int> vertex_match;
  std::vector<double> vertex_cost;
  if (!predicted.vertices.empty() && !truth.vertices.empty()) {
    // Vertices are few; their Euclidean cost matrix is computed in full.
    const auto costs = vertexCostMatrix(predicted.vertices, truth.vertices);
    vertex_match = solveAssignment(options.reference_integer_costs ? truncatedReferenceCosts(costs) : costs);
    vertex_cost.assign(vertex_match.size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < vertex_match.size(); ++i)
      if (vertex_match[i] >= 0) vertex_cost[i] = costs[i][vertex_match[i]];
  }
  out.vertices = scoreCategory(predicted.vertices, truth.vertices, vertex_match, vertex_cost,
                               int(predicted.vertices.size()), int(truth.vertices.size()));
  auto scoreGroups = [&](const PointGroups& p, const PointGroups& g) {
    PrimitiveMatching matching;
    if (!p.empty() && !g.empty()) matching = matchPrimitives(p, g, options.reference_integer_costs);
    return scoreCategory(pooledPoints(p), pooledPoints(g), std::move(matching.match), std::move(matching.matched_cost),
                         int(p.size()), int(g.size()));
  };
  out.curves = scoreGroups(predicted.curves, truth.curves);
  out.surfaces = scoreGroups(predicted.surfaces, truth.surfaces);
  out.fe = scoreLinks(predicted.fe, truth.fe, out.surfaces.match, out.curves.match);
  out.ev = scoreLinks(predicted.ev, truth.ev, out.curves.match, out.vertices.match);
  return out;
}

}  // namespace nvd::eval
