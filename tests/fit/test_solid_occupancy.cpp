// Inside and outside of a part on the grid from its UDF alone (fit/brep/solid_occupancy.h) and
// the deepest-first flood it uses (fit/brep/depth_flood.h): exact UDFs of a sphere, of a
// sphere whose shell has a hole wider than the band, of an open bowl, and of two basins.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "fit/brep/depth_flood.h"
#include "fit/brep/solid_occupancy.h"

namespace nvd::fit {
namespace {

TEST(SolidOccupancy, SphereAndEnclosedShell) {
  const int R = 33;
  UdfGrid udf(R, 4, 0.f);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) udf.at(i, j, k, 0) = float(std::abs(udf.position(i, j, k).norm() - 0.5));
  const Grid3<int8_t> occ = solidOccupancy(udf);
  const double far = 2.5 * gridSpacing(R);
  size_t wrong = 0;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const double r = udf.position(i, j, k).norm();
        const int expected = std::abs(r - 0.5) <= far ? 0 : (r < 0.5 ? 1 : -1);
        wrong += occ.at(i, j, k) != expected;
      }
  EXPECT_EQ(wrong, 0u);
  const OccupancyCounts n = countOccupancy(occ);
  EXPECT_GT(n.inside, 100u);
  EXPECT_GT(n.outside, n.inside);
  EXPECT_THROW(solidOccupancy(UdfGrid()), Error);
}

// The UDF of a sphere of radius 0.5 whose surface lacks the cap within `cap` radians of +z:
// the nearest point is on the sphere, or on the hole's rim.
UdfGrid sphereWithHoleUdf(int R, double cap) {
  UdfGrid udf(R, 4, 0.f);
  const double rim_radius = 0.5 * std::sin(cap), rim_height = 0.5 * std::cos(cap);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const Vec3d x = udf.position(i, j, k);
        const double r = x.norm(), rho = std::hypot(x.x(), x.y());
        const bool in_cap = r > 0 && x.z() / r > std::cos(cap);
        udf.at(i, j, k, 0) = float(in_cap ? std::hypot(rho - rim_radius, x.z() - rim_height) : std::abs(r - 0.5));
      }
  return udf;
}

TEST(DepthFlood, TwoBasinsMeetAtTheirSaddle) {
  // d along i: a deep basin at i = 4, a shallow one at i = 14, the saddle at i = 10 (d = 0.3).
  const int R = 17;
  UdfGrid udf(R, 4, 0.f);
  const auto depth = [](int i) { return i <= 10 ? 1.0 - 0.7 * std::abs(i - 4) / 6.0 : 0.3 + 0.3 * (4 - std::abs(i - 14)) / 4.0; };
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) udf.at(i, j, k, 0) = float(depth(i));
  const DepthFlood flood = floodByDepth(udf, 0.1f, {{udf.node(4, 8, 8), 1}, {udf.node(14, 8, 8), -1}}, 0.01);
  for (int i = 0; i < R; ++i) EXPECT_EQ(flood.label[udf.node(i, 3, 5)], i <= 10 ? 1 : -1) << "i = " << i;
  EXPECT_EQ(flood.pass[udf.node(4, 0, 0)], flood.levelOf(1.0f));
  // From the deep basin alone, the shallow one is reached over the saddle: its pass is the
  // saddle's depth, below its own.
  const DepthFlood one = floodByDepth(udf, 0.1f, {{udf.node(4, 8, 8), 1}}, 0.01);
  EXPECT_EQ(one.label[udf.node(14, 2, 2)], 1);
  EXPECT_EQ(one.pass[udf.node(14, 2, 2)], one.levelOf(udf.at(10, 2, 2)));
  EXPECT_EQ(one.pass[udf.node(13, 2, 2)], one.levelOf(udf.at(10, 2, 2)));
  EXPECT_LT(one.pass[udf.node(14, 2, 2)], one.levelOf(udf.at(14, 2, 2)));
  EXPECT_THROW(floodByDepth(udf, 0.1f, {}, 0.0), Error);
}

TEST(SolidOccupancy, InteriorLeakingThroughAGapStaysInside) {
  // A hole 3.5 voxels in radius is wider than the band (2 x 2.5 voxels) but far shallower than
  // the ball's 8-voxel-deep interior: the interior reaches the border only through it.
  const int R = 33;
  const double h = gridSpacing(R);
  const UdfGrid udf = sphereWithHoleUdf(R, std::asin(3.5 * h / 0.5));
  const DepthFlood open = floodByDepth(udf, float(2.5 * h), {{udf.node(0, 0, 0), kOutside}}, 0.1 * h);
  const size_t centre = udf.node(R / 2, R / 2, R / 2);
  ASSERT_EQ(open.label[centre], kOutside);  // the plain flood leaks in ...
  EXPECT_NEAR(open.pass[centre] * open.level, 3.5 * h, 0.5 * h);  // ... through a neck as deep as the hole is wide
  const Grid3<int8_t> occ = solidOccupancy(udf);
  size_t deep_inside = 0, wrong = 0;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const double r = udf.position(i, j, k).norm();
        if (r < 0.3) {
          ++deep_inside;
          wrong += occ.at(i, j, k) != kInside;
        }
        if (r > 0.5 + 2.5 * h && udf.at(i, j, k, 0) > 2.5 * h) wrong += occ.at(i, j, k) != kOutside;
      }
  EXPECT_GT(deep_inside, 100u);
  EXPECT_EQ(wrong, 0u);
}

TEST(SolidOccupancy, OpenBowlIsOutside) {
  // A hemispherical bowl: its hollow opens as wide as it is deep, so nothing in it is inside.
  const int R = 33;
  const Grid3<int8_t> occ = solidOccupancy(sphereWithHoleUdf(R, M_PI / 2));
  EXPECT_EQ(countOccupancy(occ).inside, 0u);
  EXPECT_EQ(occ.at(R / 2, R / 2, R / 2), kOutside);
}

}  // namespace
}  // namespace nvd::fit
