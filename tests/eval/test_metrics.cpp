// Metric values against numbers that follow from the construction (synthetic_shapes.h).
#include <gtest/gtest.h>

#include <cmath>

#include "eval/metrics.h"
#include "eval/report.h"
#include "synthetic_shapes.h"

namespace nvd::eval {
namespace {

using testing::permuted;
using testing::separatedPatches;

constexpr double kTol = 1e-6;

// The reference formulas with their 1e-6 guards, for TP true positives out of np/ng.
double guardedP(int tp, int np) { return tp / (np + kGuard); }
double guardedR(int tp, int ng) { return tp / (ng + kGuard); }
double guardedF(double p, double r) { return 2 * p * r / (p + r + kGuard); }

void expectPerfect(const CategoryMetrics& m, int n) {
  ASSERT_TRUE(m.chamfer && m.f1 && m.precision && m.recall);
  EXPECT_NEAR(*m.chamfer, 0.0, 1e-12);
  EXPECT_NEAR(*m.precision, 1.0, kTol);
  EXPECT_NEAR(*m.recall, 1.0, kTol);
  EXPECT_NEAR(*m.f1, 1.0, kTol);
  EXPECT_EQ(m.n_pred, n);
  EXPECT_EQ(m.n_gt, n);
  EXPECT_EQ(m.n_good, n);
}

TEST(EvalMetrics, GroundTruthAgainstItselfIsPerfect) {
  const EvaluationLayout gt = separatedPatches();
  const ShapeMetrics m = evaluateShape(gt, gt);
  expectPerfect(m.vertices, 8);
  expectPerfect(m.curves, 4);
  expectPerfect(m.surfaces, 4);
  ASSERT_TRUE(m.fe.f1 && m.ev.f1);
  EXPECT_NEAR(*m.fe.f1, 1.0, kTol);
  EXPECT_NEAR(*m.ev.f1, 1.0, kTol);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.surfaces.match[i], i);
}

// Surface 1 moved along its normal by `offset`: each of its points is exactly `offset` from
// its original (the grid neighbours are farther, everything else >= 0.3 away), so the pooled
// CD is offset * (n1/N) * 2 = offset / 2 and the pair cost is offset.
class ShiftedSurface : public ::testing::TestWithParam<std::pair<double, int>> {};

TEST_P(ShiftedSurface, ExactChamferAndLostAtSmallerThresholds) {
  const auto [offset, thresholds_lost] = GetParam();
  const EvaluationLayout gt = separatedPatches();
  EvaluationLayout pred = gt;
  for (Vec3f& p : pred.surfaces[1]) p.z() += float(offset);
  const ShapeMetrics m = evaluateShape(pred, gt);
  ASSERT_TRUE(m.surfaces.chamfer);
  EXPECT_NEAR(*m.surfaces.chamfer, offset / 2, kTol);
  EXPECT_NEAR(m.surfaces.matched_cost[1], offset, kTol);
  EXPECT_EQ(m.surfaces.match[1], 1);

  double p = 0, r = 0, f = 0;
  for (int t = 0; t < 5; ++t) {
    const int tp = t < thresholds_lost ? 3 : 4;
    p += guardedP(tp, 4) / 5;
    r += guardedR(tp, 4) / 5;
    f += guardedF(guardedP(tp, 4), guardedR(tp, 4)) / 5;
  }
  EXPECT_NEAR(*m.surfaces.precision, p, 1e-12);
  EXPECT_NEAR(*m.surfaces.recall, r, 1e-12);
  EXPECT_NEAR(*m.surfaces.f1, f, 1e-12);
  EXPECT_NEAR(*m.surfaces.precision, 1.0 - 0.25 * thresholds_lost / 5.0, kTol);
  EXPECT_EQ(m.surfaces.n_good, offset < kGoodThreshold ? 4 : 3);
  // Everything else is untouched, and matches ignore distance for topology.
  expectPerfect(m.curves, 4);
  EXPECT_NEAR(*m.fe.f1, 1.0, kTol);
}

INSTANTIATE_TEST_SUITE_P(Offsets, ShiftedSurface,
                         ::testing::Values(std::make_pair(0.003, 0), std::make_pair(0.015, 2),
                                           std::make_pair(0.03, 3), std::make_pair(0.07, 4)));

TEST(EvalMetrics, MissingCurveLowersRecallByOneOverNc) {
  const EvaluationLayout gt = separatedPatches(5);
  EvaluationLayout pred = gt;
  pred.curves[2].clear();  // empty primitive: removed and FE/EV re-indexed
  const ShapeMetrics m = evaluateShape(pred, gt);
  EXPECT_EQ(m.curves.n_pred, 4);
  EXPECT_NEAR(*m.curves.recall, 1.0 - 1.0 / 5.0, kTol);
  EXPECT_NEAR(*m.curves.precision, 1.0, kTol);
  // Its one FE link and two EV links are gone; the rest still match.
  EXPECT_NEAR(*m.fe.precision, 1.0, kTol);
  EXPECT_NEAR(*m.fe.recall, 4.0 / 5.0, kTol);
  EXPECT_NEAR(*m.ev.recall, 8.0 / 10.0, kTol);
  expectPerfect(m.surfaces, 5);
}

TEST(EvalMetrics, PermutedCopyKeepsPerfectTopology) {
  const EvaluationLayout gt = separatedPatches(6);
  std::vector<int> perm;
  const EvaluationLayout pred = permuted(gt, 7, &perm);
  const ShapeMetrics m = evaluateShape(pred, gt);
  expectPerfect(m.vertices, 12);
  expectPerfect(m.curves, 6);
  expectPerfect(m.surfaces, 6);
  EXPECT_NEAR(*m.fe.f1, 1.0, kTol);
  EXPECT_NEAR(*m.ev.f1, 1.0, kTol);
  for (int old = 0; old < 6; ++old) EXPECT_EQ(m.surfaces.match[perm[old]], old);
}

TEST(EvalMetrics, WrongTopologyIsCounted) {
  const EvaluationLayout gt = separatedPatches(4);
  EvaluationLayout pred = gt;
  pred.fe = {{0, 0}, {1, 1}, {2, 3}, {3, 2}};  // two of four links swapped
  const ShapeMetrics m = evaluateShape(pred, gt);
  EXPECT_NEAR(*m.fe.precision, 0.5, kTol);
  EXPECT_NEAR(*m.fe.recall, 0.5, kTol);
  EXPECT_NEAR(*m.fe.f1, guardedF(guardedP(2, 4), guardedR(2, 4)), 1e-12);
}

TEST(EvalMetrics, CategoryWithoutGroundTruthIsExcluded) {
  EvaluationLayout gt = separatedPatches();
  const EvaluationLayout pred = gt;  // predicts vertices the GT does not have
  gt.vertices.clear();
  gt.ev.clear();
  const ShapeMetrics m = evaluateShape(pred, gt);
  EXPECT_FALSE(m.vertices.chamfer);
  EXPECT_FALSE(m.vertices.f1);
  EXPECT_FALSE(m.vertices.precision);
  EXPECT_FALSE(m.ev.f1);
  EXPECT_EQ(m.vertices.n_pred, 8);
  EXPECT_EQ(m.vertices.n_gt, 0);
  expectPerfect(m.surfaces, 4);
  const std::string json = shapeJson(m);
  EXPECT_NE(json.find("\"f1_v\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"n_pred_v\": 8"), std::string::npos) << json;

  // The mean over shapes skips the excluded value instead of counting it as 0 or 0.2.
  ShapeMetrics half = evaluateShape(separatedPatches(), separatedPatches());
  half.vertices.f1 = 0.5;
  const MetricValues mean = meanMetricValues({metricValues(m), metricValues(half)});
  for (const auto& [key, value] : mean) {
    if (key == "f1_v") { EXPECT_NEAR(*value, 0.5, 1e-12); }
    if (key == "f1_s") { EXPECT_NEAR(*value, *m.surfaces.f1, 1e-12); }
  }
}

TEST(EvalMetrics, EmptyPredictionScoresZero) {
  const EvaluationLayout gt = separatedPatches();
  const ShapeMetrics m = evaluateShape(EvaluationLayout{}, gt);
  for (const CategoryMetrics* c : {&m.vertices, &m.curves, &m.surfaces}) {
    EXPECT_NEAR(*c->chamfer, 1.0, 1e-12);
    EXPECT_EQ(*c->f1, 0.0);
    EXPECT_EQ(*c->recall, 0.0);
    EXPECT_EQ(c->n_pred, 0);
  }
  EXPECT_EQ(*m.fe.f1, 0.0);
}

TEST(EvalMetrics, IntegerCostOptionGivesSameScoresOnClearCase) {
  const EvaluationLayout gt = separatedPatches();
  EvaluationLayout pred = permuted(gt, 3);
  for (Vec3f& p : pred.surfaces[0]) p.z() += 0.015f;
  EvaluationOptions reference;
  reference.reference_integer_costs = true;
  const ShapeMetrics a = evaluateShape(pred, gt), b = evaluateShape(pred, gt, reference);
  EXPECT_EQ(a.surfaces.match, b.surfaces.match);
  EXPECT_DOUBLE_EQ(*a.surfaces.f1, *b.surfaces.f1);
}

}  // namespace
}  // namespace nvd::eval
