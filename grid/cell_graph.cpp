#include "grid/cell_graph.h"

#include <algorithm>
#include <map>
#include <string>
#include <unordered_map>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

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

  // A voxel claimed in this layer holds -2 - (the smallest claiming id) until the layer ends.
  std::vector<size_t> claimed;
  for (int layer = 0; layer < o.max_growth && !frontier.empty(); ++layer) {
    claimed.clear();
    for (size_t v : frontier) {
      const int32_t id = grown[v];
      forEachNeighbour26(R, v, [&](size_t u) {
        const int32_t g = grown[u];
        if (g == -1) {
          if (udf.data[4 * u] > o.band) return;
          grown[u] = -2 - id;
          claimed.push_back(u);
        } else if (g <= -2 && -2 - g > id) {
          grown[u] = -2 - id;
        }
      });
    }
    for (size_t u : claimed) grown[u] = -2 - grown[u];
    frontier.swap(claimed);
  }
  // Contacts: every unordered 26-neighbour pair once (v and the 13 neighbours after it in C
  // order), slabs of i in parallel, each thread with its own counts.
  static const int kForward[13][3] = {{0, 0, 1},  {0, 1, -1}, {0, 1, 0},  {0, 1, 1},  {1, -1, -1},
                                      {1, -1, 0}, {1, -1, 1}, {1, 0, -1}, {1, 0, 0},  {1, 0, 1},
                                      {1, 1, -1}, {1, 1, 0},  {1, 1, 1}};
  using Counts = std::unordered_map<uint64_t, int64_t>;
  tbb::enumerable_thread_specific<Counts> per_thread;
  tbb::parallel_for(tbb::blocked_range<int>(0, R, 4), [&](const tbb::blocked_range<int>& slab) {
    Counts& counts = per_thread.local();
    for (int i = slab.begin(); i < slab.end(); ++i)
      for (int j = 0; j < R; ++j)
        for (int k = 0; k < R; ++k) {
          const int32_t a = grown[(size_t(i) * R + j) * R + k];
          if (a < 0) continue;
          for (const auto& d : kForward) {
            const int x = i + d[0], y = j + d[1], z = k + d[2];
            if (x >= R || y < 0 || y >= R || z < 0 || z >= R) continue;
            const int32_t b = grown[(size_t(x) * R + y) * R + z];
            if (b >= 0 && b != a) ++counts[(uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b))];
          }
        }
  });
  std::map<std::pair<int, int>, int64_t> contacts;
  for (const Counts& counts : per_thread)
    for (const auto& [key, c] : counts) contacts[{int(key >> 32), int(key & 0xffffffffu)}] += c;
  for (const auto& [pair, c] : contacts) graph.edges.push_back({pair.first, pair.second, c});
  return graph;
}

}  // namespace nvd::grid
