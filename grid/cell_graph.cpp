#include "grid/cell_graph.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/error.h"

namespace nvd::grid {

CellGraph buildCellGraph(const UdfGrid& udf, LabelGrid& labels, int count, const CellGraphOptions& o) {
  if (labels.resolution != udf.resolution) throw Error("cell graph: the label grid and the UDF differ in resolution");
  const int R = labels.resolution;
  const size_t n = labels.nodeCount();
  CellGraph graph;
  std::vector<int64_t> sizes(std::max(count, 0), 0);
  for (int32_t l : labels.data) {
    if (l >= count) throw Error("cell graph: label " + std::to_string(l) + " is not below the cell count");
    if (l >= 0) ++sizes[l];
  }
  std::vector<int> remap(sizes.size(), -1);
  for (size_t c = 0; c < sizes.size(); ++c) {
    if (sizes[c] >= o.min_cell_voxels) {
      remap[c] = int(graph.cell_voxels.size());
      graph.cell_voxels.push_back(sizes[c]);
    } else if (sizes[c] > 0) {
      graph.dropped.push_back({int(c), sizes[c]});
    }
  }
  for (auto& l : labels.data)
    if (l >= 0) l = remap[l];

  // Growth in lockstep layers into band voxels without a cell.
  graph.grown = labels;
  auto& grown = graph.grown.data;
  std::vector<size_t> frontier;
  for (size_t v = 0; v < n; ++v)
    if (grown[v] >= 0) frontier.push_back(v);

  for (int layer = 0; layer < o.max_growth && !frontier.empty(); ++layer) {
    std::vector<std::pair<size_t, int32_t>> claims;
    for (size_t v : frontier)
      forEachNeighbour26(R, v, [&](size_t u) {
        if (grown[u] < 0 && udf.data[4 * u] <= o.band) claims.push_back({u, grown[v]});
      });
    std::sort(claims.begin(), claims.end());
    frontier.clear();
    for (size_t c = 0; c < claims.size(); ++c) {
      if (c > 0 && claims[c].first == claims[c - 1].first) continue;  // smallest id wins
      grown[claims[c].first] = claims[c].second;
      frontier.push_back(claims[c].first);
    }
  }

  std::map<std::pair<int, int>, int64_t> contacts;
  for (size_t v = 0; v < n; ++v) {
    const int32_t a = grown[v];
    if (a < 0) continue;
    forEachNeighbour26(R, v, [&](size_t u) {
      const int32_t b = grown[u];
      if (u > v && b >= 0 && b != a) ++contacts[{std::min(a, b), std::max(a, b)}];
    });
  }
  for (const auto& [pair, c] : contacts) graph.edges.push_back({pair.first, pair.second, c});
  return graph;
}

}  // namespace nvd::grid
