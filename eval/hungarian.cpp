#include "eval/hungarian.h"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace nvd::eval {

namespace {

// Rows <= cols. Potentials u (rows) and v (cols) keep every reduced cost c - u - v >= 0;
// each row is inserted by growing a Dijkstra-like tree over columns until a free column is
// reached, then the path of alternating edges is flipped. Index 0 is a virtual column that
// holds the row being inserted.
std::vector<int> solveWide(const std::vector<std::vector<double>>& c, int rows, int cols) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0);
  std::vector<int> row_of_col(cols + 1, 0), previous_col(cols + 1, 0);
  for (int row = 1; row <= rows; ++row) {
    row_of_col[0] = row;
    int col0 = 0;
    std::vector<double> slack(cols + 1, inf);
    std::vector<char> in_tree(cols + 1, 0);
    do {
      in_tree[col0] = 1;
      const int i0 = row_of_col[col0];
      double delta = inf;
      int next_col = -1;
      for (int j = 1; j <= cols; ++j) {
        if (in_tree[j]) continue;
        const double reduced = c[i0 - 1][j - 1] - u[i0] - v[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          previous_col[j] = col0;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next_col = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (in_tree[j]) {
          u[row_of_col[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      col0 = next_col;
    } while (row_of_col[col0] != 0);
    do {
      const int col1 = previous_col[col0];
      row_of_col[col0] = row_of_col[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<int> col_of_row(rows, -1);
  for (int j = 1; j <= cols; ++j)
    if (row_of_col[j] != 0) col_of_row[row_of_col[j] - 1] = j - 1;
  return col_of_row;
}

}  // namespace

std::vector<int> solveAssignment(const std::vector<std::vector<double>>& costs) {
  const int rows = int(costs.size());
  if (rows == 0) return {};
  const int cols = int(costs[0].size());
  for (int i = 0; i < rows; ++i) {
    if (int(costs[i].size()) != cols)
      throw Error("assignment: cost row " + std::to_string(i) + " has " + std::to_string(costs[i].size()) +
                  " entries, expected " + std::to_string(cols));
    for (int j = 0; j < cols; ++j)
      if (!std::isfinite(costs[i][j]))
        throw Error("assignment: cost (" + std::to_string(i) + "," + std::to_string(j) + ") is not finite");
  }
  if (cols == 0) return std::vector<int>(rows, -1);
  if (rows <= cols) return solveWide(costs, rows, cols);

  std::vector<std::vector<double>> transposed(cols, std::vector<double>(rows));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) transposed[j][i] = costs[i][j];
  const std::vector<int> row_of_col = solveWide(transposed, cols, rows);
  std::vector<int> col_of_row(rows, -1);
  for (int j = 0; j < cols; ++j) col_of_row[row_of_col[j]] = j;
  return col_of_row;
}

std::vector<std::vector<double>> truncatedReferenceCosts(const std::vector<std::vector<double>>& costs) {
  std::vector<std::vector<double>> out = costs;
  for (auto& row : out)
    for (double& value : row) value = std::trunc(value * 1e4);
  return out;
}

}  // namespace nvd::eval
