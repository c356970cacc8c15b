#include <gtest/gtest.h>

#include <map>
#include <random>

#include "grid/ccl.h"
#include "tests/support/gpu_test.h"

using namespace nvd;
using namespace nvd::grid;

namespace {

class GridCcl : public nvd::testing::GpuTest {
 protected:
  // GPU and CPU must induce the same partition (a bijection between labels that maps
  // background to background); both number by smallest voxel, so the grids are equal too.
  void expectSamePartition(const Grid3<uint8_t>& volume) {
    const Components gpu_c = labelComponents(context(), volume);
    const Components cpu_c = labelComponentsReference(volume);
    ASSERT_EQ(gpu_c.count, cpu_c.count);
    std::map<int, int> forward, backward;
    for (size_t v = 0; v < volume.data.size(); ++v) {
      const int a = gpu_c.labels.data[v], b = cpu_c.labels.data[v];
      ASSERT_EQ(a < 0, volume.data[v] == 0) << v;
      ASSERT_EQ(b < 0, volume.data[v] == 0) << v;
      if (a < 0) continue;
      auto f = forward.emplace(a, b).first;
      auto r = backward.emplace(b, a).first;
      ASSERT_EQ(f->second, b) << "GPU label " << a << " spans two CPU components";
      ASSERT_EQ(r->second, a) << "CPU label " << b << " spans two GPU components";
    }
    EXPECT_EQ(int(forward.size()), cpu_c.count);
    EXPECT_EQ(gpu_c.labels.data, cpu_c.labels.data);
  }
};

Grid3<uint8_t> randomVolume(int R, double density, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution on(density);
  Grid3<uint8_t> g(R, 1);
  for (auto& v : g.data) v = on(rng) ? 1 : 0;
  return g;
}

}  // namespace

// 26-connectivity site percolation threshold is about 0.097; sample around it.
TEST_F(GridCcl, RandomVolumesNearPercolation) {
  uint32_t seed = 1;
  for (int R : {1, 2, 3, 7, 16, 33, 64})
    for (double density : {0.05, 0.1, 0.15, 0.3, 0.6}) expectSamePartition(randomVolume(R, density, seed++));
}

TEST_F(GridCcl, SingleVoxelAndFullVolumes) {
  for (int R : {1, 5, 40}) {
    Grid3<uint8_t> full(R, 1, 1);
    expectSamePartition(full);
    EXPECT_EQ(labelComponents(context(), full).count, 1);
    Grid3<uint8_t> empty(R, 1, 0);
    EXPECT_EQ(labelComponents(context(), empty).count, 0);
    Grid3<uint8_t> single(R, 1, 0);
    single.at(R / 2, R - 1, 0) = 1;
    expectSamePartition(single);
    EXPECT_EQ(labelComponents(context(), single).count, 1);
  }
}

// A square spiral in every slab: one long component that forces many union-find merges.
TEST_F(GridCcl, Spirals) {
  const int R = 48;
  Grid3<uint8_t> g(R, 1, 0);
  for (int i = 0; i < R; i += 4) {
    int x = 0, y = 0, dx = 1, dy = 0, lo = 0, hi = R - 1;
    for (int step = 0; step < R * R; ++step) {
      g.at(i, x, y) = 1;
      g.at(i + 1 < R ? i + 1 : i, x, y) = 1;
      int nx = x + 2 * dx, ny = y + 2 * dy;
      if (nx < lo || nx > hi || ny < lo || ny > hi) {
        const int t = dx;
        dx = -dy;
        dy = t;
        if (dx == 1 && dy == 0) { lo += 2; hi -= 2; }
        nx = x + dx;
        ny = y + dy;
        if (nx < lo - 2 || nx > hi + 2 || ny < lo - 2 || ny > hi + 2 || lo > hi) break;
      }
      x = x + dx;
      y = y + dy;
    }
  }
  expectSamePartition(g);
}

// Comb teeth joined only at the far end, and diagonal-only contacts that 26-connectivity
// must join (6-connectivity would not).
TEST_F(GridCcl, CombsAndDiagonals) {
  const int R = 40;
  Grid3<uint8_t> comb(R, 1, 0);
  for (int t = 0; t < R; t += 2)
    for (int y = 0; y < R - 1; ++y) comb.at(t, y, 5) = 1;
  for (int x = 0; x < R; ++x) comb.at(x, R - 1, 5) = 1;
  expectSamePartition(comb);
  EXPECT_EQ(labelComponents(context(), comb).count, 1);

  Grid3<uint8_t> diagonal(R, 1, 0);
  for (int i = 0; i < R; ++i) diagonal.at(i, i, R - 1 - i) = 1;
  expectSamePartition(diagonal);
  EXPECT_EQ(labelComponents(context(), diagonal).count, 1);
}

TEST_F(GridCcl, LargestSize257) {
  expectSamePartition(randomVolume(257, 0.12, 99));
}

// The label grid binds as r32ui texels, so a grid whose labels exceed maxStorageBufferRange
// (R = 323 on lavapipe's 128 MiB) still gets the reference's labels, the last voxels included.
TEST_F(GridCcl, LabelsBeyondTheStorageBufferRange) {
  const int R = resolutionPastStorageRange();
  if (R == 0) GTEST_SKIP() << "this device's limits leave no grid between the two ranges";
  Grid3<uint8_t> volume = randomVolume(R, 0.12, 7);
  // A component made only of the grid's last voxels, past the 32-bit binding's end.
  for (int j = R - 3; j < R; ++j)
    for (int k = 0; k < R; ++k) volume.at(R - 2, j, k) = 0;
  for (int k = R / 2; k < R; ++k) volume.at(R - 1, R - 1, k) = 1;
  expectSamePartition(volume);
}
