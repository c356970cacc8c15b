#pragma once
// Minimum-cost one-to-one assignment on a rectangular cost matrix (Hungarian method in its
// shortest-augmenting-path form with dual potentials, O(n^2 m) for n <= m). Exactly
// min(rows, cols) pairs are matched, as libhungarian does in the reference evaluation.
//
// The reference feeds libhungarian int(1e4 * cost) (truncation). We solve on the double
// costs by default: truncation makes every pair of costs closer than 1e-4 a tie, so the
// matching (and the threshold-free topology scores built on it) depends on tie-breaking
// order; the thresholds themselves are applied to the double costs in both versions.
// `truncatedReferenceCosts` reproduces the reference input when comparing numbers with it.
#include <vector>

namespace nvd::eval {

// costs[i][j], every row the same length. Returns, for each row, its column or -1 (rows
// left over when rows > cols). Throws nvd::Error on ragged or non-finite input.
std::vector<int> solveAssignment(const std::vector<std::vector<double>>& costs);

// floor(1e4 * cost) for cost >= 0, the integer matrix the reference solves.
std::vector<std::vector<double>> truncatedReferenceCosts(const std::vector<std::vector<double>>& costs);

}  // namespace nvd::eval
