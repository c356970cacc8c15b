// CPU reference of labelComponents: sequential union-find over the same 13 preceding
// neighbours, roots kept at the smallest index, components numbered in voxel order.
#include <numeric>
#include <vector>

#include "core/error.h"
#include "grid/ccl.h"

namespace nvd::grid {

namespace {

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];  // path halving
    x = parent[x];
  }
  return x;
}

}  // namespace

Components labelComponentsReference(const Grid3<uint8_t>& voxels) {
  if (voxels.resolution < 1 || voxels.channels != 1) throw Error("ccl: the voxel grid must have one channel and R >= 1");
  const int R = voxels.resolution;
  const size_t n = voxels.nodeCount();
  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const size_t v = voxels.node(i, j, k);
        if (!voxels.data[v]) continue;
        for (int dx = -1; dx <= 0; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              if (dx == 0 && (dy > 0 || (dy == 0 && dz >= 0))) continue;
              const int x = i + dx, y = j + dy, z = k + dz;
              if (x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
              const size_t u = voxels.node(x, y, z);
              if (!voxels.data[u]) continue;
              uint32_t a = findRoot(parent, uint32_t(v)), b = findRoot(parent, uint32_t(u));
              if (a == b) continue;
              if (a > b) std::swap(a, b);
              parent[b] = a;
            }
      }
  Components c;
  c.labels = LabelGrid(R, 1, -1);
  std::vector<int32_t> id_of_root(n, -1);
  for (size_t v = 0; v < n; ++v) {
    if (!voxels.data[v]) continue;
    const uint32_t root = findRoot(parent, uint32_t(v));
    if (id_of_root[root] < 0) id_of_root[root] = c.count++;
    c.labels.data[v] = id_of_root[root];
  }
  return c;
}

}  // namespace nvd::grid
