#pragma once
// Hungarian matching of curves or surfaces on the pair cost C(P_i,G_j) of chamfer.h without
// computing every C exactly (a shape with 200 surfaces and 150k points would need 60M
// nearest-neighbour queries). The result is still an exact optimum of the full matrix:
//
//   L(i,j) <= C(i,j) is a cheap bounding-box bound (KdTree::meanDistanceLowerBoundFrom).
//   C is computed up front for every pair with L < 0.1 (every pair that could count at a
//   threshold) and for each row's and column's smallest L. Then repeat: solve on
//   M = C where known, L elsewhere; if the optimum uses only known entries, its cost under C
//   equals its cost under M, which is <= M(A) <= C(A) for every other assignment A, so it is
//   optimal for C. Otherwise compute the entries it used (and, in their rows and columns, the
//   entries whose bound is below the new value) and solve again.
//
// Ties between equally good assignments may be broken differently from a full solve.
#include <vector>

#include "eval/chamfer.h"

namespace nvd::eval {

struct PrimitiveMatching {
  std::vector<int> match;            // per predicted primitive: GT index or -1
  std::vector<double> matched_cost;  // exact C of the match, NaN when unmatched
  size_t exact_pairs = 0;            // pair costs computed exactly (of rows*cols)
  int rounds = 0;                    // assignment solves
};

// Groups must be non-empty. `reference_integer_costs` solves on int(1e4*cost) like the
// reference (truncation is monotone, so the bound argument holds unchanged).
PrimitiveMatching matchPrimitives(const PointGroups& predicted, const PointGroups& truth,
                                  bool reference_integer_costs = false);

}  // namespace nvd::eval
