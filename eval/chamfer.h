#pragma once
// Distances between point sets, as defined in the reference evaluation (notes §6):
//   one-way mean  M(A→B) = mean_{a∈A} min_{b∈B} ‖a−b‖          (Euclidean, not squared)
//   Chamfer       CD(P,G) = M(P→G) + M(G→P)                     (the sum of the two means)
//   pair cost     C(P_i,G_j) = ½ (M(P_i→G_j) + M(G_j→P_i))       (curves and surfaces)
//   vertex cost   C(p_i,g_j) = ‖p_i − g_j‖
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "core/kd_tree.h"

namespace nvd::eval {

using PointGroups = std::vector<std::vector<Vec3f>>;

double oneWayMeanDistance(const std::vector<Vec3f>& from, const KdTree& to);

// Category Chamfer distance on the pooled point sets. nullopt when the ground truth is empty
// (the category is excluded; the reference writes 0 there); 1 when only the prediction is
// empty, as in the reference.
std::optional<double> chamferDistance(const std::vector<Vec3f>& predicted, const std::vector<Vec3f>& truth);

// costs[i][j] = C(predicted[i], truth[j]) for every pair, exactly (pairs run in parallel); groups
// must be non-empty. evaluateShape uses the cheaper matchPrimitives (primitive_matching.h).
std::vector<std::vector<double>> primitiveCostMatrix(const PointGroups& predicted, const PointGroups& truth);
std::vector<std::vector<double>> vertexCostMatrix(const std::vector<Vec3f>& predicted,
                                                  const std::vector<Vec3f>& truth);

}  // namespace nvd::eval
