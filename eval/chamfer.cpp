#include "eval/chamfer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "core/error.h"

namespace nvd::eval {

double oneWayMeanDistance(const std::vector<Vec3f>& from, const KdTree& to) {
  if (from.empty()) return 0.0;
  double sum = 0.0;
  for (const Vec3f& p : from) sum += to.nearestDistance(p);
  return sum / double(from.size());
}

std::optional<double> chamferDistance(const std::vector<Vec3f>& predicted, const std::vector<Vec3f>& truth) {
  if (truth.empty()) return std::nullopt;
  if (predicted.empty()) return 1.0;
  double forward = 0.0, backward = 0.0;
  KdTree predicted_tree, truth_tree;
  tbb::parallel_invoke([&] { predicted_tree = KdTree(predicted); }, [&] { truth_tree = KdTree(truth); });
  tbb::parallel_invoke([&] { forward = truth_tree.meanNearestDistanceFrom(predicted_tree); },
                       [&] { backward = predicted_tree.meanNearestDistanceFrom(truth_tree); });
  return forward + backward;
}

std::vector<std::vector<double>> primitiveCostMatrix(const PointGroups& predicted, const PointGroups& truth) {
  for (const auto& g : predicted)
    if (g.empty()) throw Error("primitive cost: empty predicted primitive");
  for (const auto& g : truth)
    if (g.empty()) throw Error("primitive cost: empty ground-truth primitive");
  const size_t rows = predicted.size(), cols = truth.size();
  std::vector<KdTree> predicted_trees(rows), truth_trees(cols);
  tbb::parallel_for(size_t(0), rows + cols, [&](size_t k) {
    if (k < rows) predicted_trees[k] = KdTree(predicted[k]);
    else truth_trees[k - rows] = KdTree(truth[k - rows]);
  });
  std::vector<std::vector<double>> costs(rows, std::vector<double>(cols, 0.0));
  // One task per pair: a shape has few primitives but they can be large, so rows alone
  // would leave cores idle.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rows * cols), [&](const tbb::blocked_range<size_t>& range) {
    for (size_t k = range.begin(); k < range.end(); ++k) {
      const size_t i = k / cols, j = k % cols;
      costs[i][j] = 0.5 * (truth_trees[j].meanNearestDistanceFrom(predicted_trees[i]) +
                           predicted_trees[i].meanNearestDistanceFrom(truth_trees[j]));
    }
  });
  return costs;
}

std::vector<std::vector<double>> vertexCostMatrix(const std::vector<Vec3f>& predicted,
                                                  const std::vector<Vec3f>& truth) {
  std::vector<std::vector<double>> costs(predicted.size(), std::vector<double>(truth.size()));
  for (size_t i = 0; i < predicted.size(); ++i)
    for (size_t j = 0; j < truth.size(); ++j)
      costs[i][j] = (predicted[i].cast<double>() - truth[j].cast<double>()).norm();
  return costs;
}

}  // namespace nvd::eval
