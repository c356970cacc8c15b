#pragma once
// A dense R^3 grid of nodes spanning [-1,1]^3 inclusive: node (i,j,k) sits at
// (x_i, y_j, z_k) with x_i = -1 + 2i/(R-1). Storage is C order, index [i][j][k], with
// `channels` values per node (the same layout `nvd udf` writes as .npy).
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace nvd {

inline double gridNodeCoordinate(int i, int resolution) {
  return -1.0 + 2.0 * double(i) / double(resolution - 1);
}
inline double gridSpacing(int resolution) { return 2.0 / double(resolution - 1); }

template <class T>
struct Grid3 {
  int resolution = 0;
  int channels = 1;
  std::vector<T> data;

  Grid3() = default;
  Grid3(int r, int c, T fill = T{}) : resolution(r), channels(c), data(size_t(r) * r * r * c, fill) {}

  size_t nodeCount() const { return size_t(resolution) * resolution * resolution; }
  size_t node(int i, int j, int k) const { return (size_t(i) * resolution + j) * resolution + k; }
  T& at(int i, int j, int k, int c = 0) { return data[node(i, j, k) * channels + c]; }
  const T& at(int i, int j, int k, int c = 0) const { return data[node(i, j, k) * channels + c]; }
  Vec3d position(int i, int j, int k) const {
    return {gridNodeCoordinate(i, resolution), gridNodeCoordinate(j, resolution),
            gridNodeCoordinate(k, resolution)};
  }
};

// Calls fn(u) for the node index u of every 26-neighbour of node v (C order) inside an R^3
// grid: the connectivity of cells, growth and contacts.
template <class Fn>
void forEachNeighbour26(int R, size_t v, Fn&& fn) {
  const int i = int(v / (size_t(R) * R)), j = int((v / R) % R), k = int(v % R);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const int x = i + dx, y = j + dy, z = k + dz;
        if ((dx | dy | dz) == 0 || x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
        fn((size_t(x) * R + y) * R + z);
      }
}

// Stage types of the pipeline (docs/architecture.md).
using UdfGrid = Grid3<float>;          // 4 channels: d, gx, gy, gz (g points to the surface)
using BoundaryMask = Grid3<uint8_t>;   // 1 = Voronoi boundary voxel
using LabelGrid = Grid3<int32_t>;      // cell id per node, -1 = not in any cell

}  // namespace nvd
