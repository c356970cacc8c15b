// Hungarian against brute force (the kd-tree's linear-scan test is in tests/core).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"
#include "eval/chamfer.h"
#include "eval/hungarian.h"
#include "eval/primitive_matching.h"

namespace nvd::eval {
namespace {

// Minimum over all injective maps from the smaller side into the larger one.
double bruteForceMinimum(const std::vector<std::vector<double>>& c) {
  const int rows = int(c.size()), cols = int(c[0].size());
  const bool wide = rows <= cols;
  const int small = std::min(rows, cols), large = std::max(rows, cols);
  std::vector<int> pick(large);
  std::iota(pick.begin(), pick.end(), 0);
  double best = INFINITY;
  // Every permutation of the large side; its first `small` entries are one injective map.
  do {
    double sum = 0;
    for (int k = 0; k < small; ++k) sum += wide ? c[k][pick[k]] : c[pick[k]][k];
    best = std::min(best, sum);
  } while (std::next_permutation(pick.begin(), pick.end()));
  return best;
}

TEST(EvalHungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  std::uniform_int_distribution<int> coarse(0, 3);  // many ties
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + trial % 6, cols = 1 + (trial / 6) % 6;
    std::vector<std::vector<double>> c(rows, std::vector<double>(cols));
    for (auto& row : c)
      for (double& x : row) x = (trial % 3 == 0) ? coarse(rng) : value(rng);
    const std::vector<int> assignment = solveAssignment(c);
    ASSERT_EQ(int(assignment.size()), rows);
    std::vector<char> used(cols, 0);
    int matched = 0;
    double sum = 0;
    for (int i = 0; i < rows; ++i) {
      if (assignment[i] < 0) continue;
      ASSERT_LT(assignment[i], cols);
      ASSERT_FALSE(used[assignment[i]]) << "column used twice";
      used[assignment[i]] = 1;
      ++matched;
      sum += c[i][assignment[i]];
    }
    EXPECT_EQ(matched, std::min(rows, cols));
    EXPECT_NEAR(sum, bruteForceMinimum(c), 1e-9) << rows << "x" << cols << " trial " << trial;
  }
}

TEST(EvalHungarian, KnownThreeByThree) {
  const std::vector<std::vector<double>> c = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
  EXPECT_EQ(solveAssignment(c), (std::vector<int>{1, 0, 2}));  // 1 + 2 + 2 = 5
}

TEST(EvalHungarian, RejectsBadInput) {
  EXPECT_THROW(solveAssignment({{1, 2}, {3}}), Error);
  EXPECT_THROW(solveAssignment({{1, NAN}}), Error);
  EXPECT_TRUE(solveAssignment({}).empty());
}

TEST(EvalHungarian, TruncatedCostsAreTheReferenceIntegers) {
  const auto t = truncatedReferenceCosts({{0.01239, 0.5}});
  EXPECT_EQ(t[0][0], 123.0);
  EXPECT_EQ(t[0][1], 5000.0);
}

TEST(EvalChamfer, SumOfOneWayMeans) {
  // P = {0, 1} on a line, G = {0}: M(P→G) = 0.5, M(G→P) = 0, CD = 0.5; the pair cost is 0.25.
  const std::vector<Vec3f> p = {Vec3f(0, 0, 0), Vec3f(1, 0, 0)}, g = {Vec3f(0, 0, 0)};
  EXPECT_DOUBLE_EQ(*chamferDistance(p, g), 0.5);
  EXPECT_DOUBLE_EQ(primitiveCostMatrix({p}, {g})[0][0], 0.25);
  EXPECT_FALSE(chamferDistance(p, {}));
  EXPECT_DOUBLE_EQ(*chamferDistance({}, g), 1.0);
  EXPECT_DOUBLE_EQ(vertexCostMatrix({Vec3f(3, 4, 0)}, {Vec3f::Zero()})[0][0], 5.0);
}

// Blobs of points; `related` predictions are jittered copies of GT blobs, the others are
// independent (far, unmatched-looking), which forces the lazy matching through several rounds.
PointGroups randomBlobs(std::mt19937& rng, int count, float extent, const PointGroups* near = nullptr) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  PointGroups groups;
  for (int g = 0; g < count; ++g) {
    Vec3f centre(extent * u(rng), extent * u(rng), extent * u(rng));
    if (near && g < int(near->size()) && u(rng) < 0.6f) centre = (*near)[g][0] + Vec3f::Constant(0.03f * u(rng));
    std::vector<Vec3f> points(10 + int(40 * u(rng)));
    for (auto& p : points) p = centre + 0.05f * Vec3f(u(rng), u(rng), u(rng));
    groups.push_back(points);
  }
  return groups;
}

TEST(EvalPrimitiveMatching, LazyMatchingIsAnExactOptimum) {
  std::mt19937 rng(9);
  int multi_round = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const float extent = (trial % 2) ? 3.0f : 0.5f;
    const PointGroups truth = randomBlobs(rng, 2 + trial % 9, extent);
    const PointGroups predicted = randomBlobs(rng, 2 + (trial / 3) % 9, extent, &truth);
    const auto full = primitiveCostMatrix(predicted, truth);
    const std::vector<int> reference = solveAssignment(full);
    double reference_total = 0;
    for (size_t i = 0; i < reference.size(); ++i)
      if (reference[i] >= 0) reference_total += full[i][reference[i]];

    for (bool integer : {false, true}) {
      const PrimitiveMatching lazy = matchPrimitives(predicted, truth, integer);
      double total = 0;
      int matched = 0;
      for (size_t i = 0; i < lazy.match.size(); ++i) {
        if (lazy.match[i] < 0) continue;
        ++matched;
        EXPECT_NEAR(lazy.matched_cost[i], full[i][lazy.match[i]], 1e-12);
        total += integer ? std::trunc(1e4 * full[i][lazy.match[i]]) : full[i][lazy.match[i]];
      }
      EXPECT_EQ(matched, int(std::min(predicted.size(), truth.size())));
      if (integer) {
        const auto truncated = truncatedReferenceCosts(full);
        const std::vector<int> best = solveAssignment(truncated);
        double best_total = 0;
        for (size_t i = 0; i < best.size(); ++i)
          if (best[i] >= 0) best_total += truncated[i][best[i]];
        EXPECT_NEAR(total, best_total, 1e-9) << "trial " << trial;
      } else {
        EXPECT_NEAR(total, reference_total, 1e-9) << "trial " << trial;
        if (lazy.rounds > 1) ++multi_round;
      }
    }
  }
  EXPECT_GT(multi_round, 0);  // the re-solve path was exercised
}

}  // namespace
}  // namespace nvd::eval
