#include "eval/primitive_matching.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.h"
#include "core/kd_tree.h"
#include "eval/hungarian.h"

namespace nvd::eval {

namespace {

constexpr double kEagerBound = 0.1;     // the largest detection threshold
constexpr int kMaxLazyRounds = 64;      // then everything is computed (same answer, bounded time)
// Guards the bound against summation-order rounding so that it never exceeds the exact mean.
constexpr double kBoundShrink = 1.0 - 1e-9;

}  // namespace

PrimitiveMatching matchPrimitives(const PointGroups& predicted, const PointGroups& truth,
                                  bool reference_integer_costs) {
  for (const auto& g : predicted)
    if (g.empty()) throw Error("primitive matching: empty predicted primitive");
  for (const auto& g : truth)
    if (g.empty()) throw Error("primitive matching: empty ground-truth primitive");
  const size_t rows = predicted.size(), cols = truth.size();
  PrimitiveMatching result;
  result.match.assign(rows, -1);
  result.matched_cost.assign(rows, std::numeric_limits<double>::quiet_NaN());
  if (rows == 0 || cols == 0) return result;

  std::vector<KdTree> predicted_trees(rows), truth_trees(cols);
  tbb::parallel_for(size_t(0), rows + cols, [&](size_t k) {
    if (k < rows) predicted_trees[k] = KdTree(predicted[k]);
    else truth_trees[k - rows] = KdTree(truth[k - rows]);
  });

  std::vector<double> bound(rows * cols), exact(rows * cols, -1.0);  // exact < 0: not computed
  tbb::parallel_for(size_t(0), rows * cols, [&](size_t k) {
    const size_t i = k / cols, j = k % cols;
    bound[k] = kBoundShrink * 0.5 *
               (truth_trees[j].meanDistanceLowerBoundFrom(predicted_trees[i]) +
                predicted_trees[i].meanDistanceLowerBoundFrom(truth_trees[j]));
  });
  auto computeExact = [&](std::vector<size_t> wanted) {
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    wanted.erase(std::remove_if(wanted.begin(), wanted.end(), [&](size_t k) { return exact[k] >= 0; }), wanted.end());
    tbb::parallel_for(size_t(0), wanted.size(), [&](size_t n) {
      const size_t k = wanted[n], i = k / cols, j = k % cols;
      exact[k] = 0.5 * (truth_trees[j].meanNearestDistanceFrom(predicted_trees[i]) +
                        predicted_trees[i].meanNearestDistanceFrom(truth_trees[j]));
    });
    result.exact_pairs += wanted.size();
  };

  std::vector<size_t> wanted;
  for (size_t i = 0; i < rows; ++i) {
    size_t best = i * cols;
    for (size_t j = 0; j < cols; ++j) {
      const size_t k = i * cols + j;
      if (bound[k] < kEagerBound) wanted.push_back(k);
      if (bound[k] < bound[best]) best = k;
    }
    wanted.push_back(best);
  }
  for (size_t j = 0; j < cols; ++j) {
    size_t best = j;
    for (size_t i = 0; i < rows; ++i)
      if (bound[i * cols + j] < bound[best]) best = i * cols + j;
    wanted.push_back(best);
  }
  computeExact(std::move(wanted));

  std::vector<std::vector<double>> costs(rows, std::vector<double>(cols));
  std::vector<int> assignment;
  for (;;) {
    const bool last_round = result.rounds >= kMaxLazyRounds;
    if (last_round) {
      std::vector<size_t> all(rows * cols);
      for (size_t k = 0; k < all.size(); ++k) all[k] = k;
      computeExact(std::move(all));
    }
    for (size_t i = 0; i < rows; ++i)
      for (size_t j = 0; j < cols; ++j) {
        const size_t k = i * cols + j;
        costs[i][j] = exact[k] >= 0 ? exact[k] : bound[k];
      }
    assignment = solveAssignment(reference_integer_costs ? truncatedReferenceCosts(costs) : costs);
    ++result.rounds;

    std::vector<size_t> used_unknown;
    for (size_t i = 0; i < rows; ++i)
      if (assignment[i] >= 0 && exact[i * cols + assignment[i]] < 0) used_unknown.push_back(i * cols + assignment[i]);
    if (used_unknown.empty() || last_round) break;
    computeExact(used_unknown);
    // Entries of the same rows and columns whose bound is below the value just found are
    // the ones that could replace it; computing them now saves rounds.
    std::vector<size_t> rivals;
    for (size_t k : used_unknown) {
      const size_t i = k / cols, j = k % cols;
      for (size_t jj = 0; jj < cols; ++jj)
        if (bound[i * cols + jj] < exact[k]) rivals.push_back(i * cols + jj);
      for (size_t ii = 0; ii < rows; ++ii)
        if (bound[ii * cols + j] < exact[k]) rivals.push_back(ii * cols + j);
    }
    computeExact(std::move(rivals));
  }

  for (size_t i = 0; i < rows; ++i)
    if (assignment[i] >= 0) {
      result.match[i] = assignment[i];
      result.matched_cost[i] = exact[i * cols + assignment[i]];
    }
  return result;
}

}  // namespace nvd::eval
