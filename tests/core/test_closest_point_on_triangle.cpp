// core/closest_point_on_triangle.h: hand-computed cases for every region, and random
// queries against a dense sampling of the triangle, in double and in float.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <Eigen/Geometry>

#include "core/closest_point_on_triangle.h"
#include "core/geometry.h"

namespace nvd {
namespace {

TEST(CoreClosestPointOnTriangle, EveryRegionByHand) {
  // Right triangle a = 0, b = (2,0,0), c = (0,2,0) in the z = 0 plane.
  const Vec3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  struct Case {
    Vec3d p, expected;
    TriangleRegion region;
  };
  const Case cases[] = {
      {{-1, -1, 3}, {0, 0, 0}, TriangleRegion::VertexA},
      {{3, -0.5, 1}, {2, 0, 0}, TriangleRegion::VertexB},
      {{-0.5, 3, -1}, {0, 2, 0}, TriangleRegion::VertexC},
      {{1, -2, 0}, {1, 0, 0}, TriangleRegion::EdgeAB},
      {{-3, 0.5, 2}, {0, 0.5, 0}, TriangleRegion::EdgeCA},
      {{2, 2, 0}, {1, 1, 0}, TriangleRegion::EdgeBC},
      {{0.5, 0.25, -4}, {0.5, 0.25, 0}, TriangleRegion::Interior},
  };
  for (const Case& t : cases) {
    const auto r = closestPointOnTriangle(t.p, a, b, c);
    EXPECT_LT((r.point - t.expected).norm(), 1e-12) << t.p.transpose();
    EXPECT_EQ(r.region, t.region) << t.p.transpose();
  }
}

TEST(CoreClosestPointOnTriangle, RandomQueriesMatchDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  constexpr int kSteps = 200;
  for (int t = 0; t < 40; ++t) {
    const Vec3d a(coord(rng), coord(rng), coord(rng)), b(coord(rng), coord(rng), coord(rng)),
        c(coord(rng), coord(rng), coord(rng));
    if ((b - a).cross(c - a).norm() < 0.05) continue;  // sliver: the sampling would be too coarse
    const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    for (int q = 0; q < 10; ++q) {
      const Vec3d p(2 * coord(rng), 2 * coord(rng), 2 * coord(rng));
      const auto r = closestPointOnTriangle(p, a, b, c);
      double sampled = INFINITY;
      for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; i + j <= kSteps; ++j) {
          const Vec3d s = a + (b - a) * (double(i) / kSteps) + (c - a) * (double(j) / kSteps);
          sampled = std::min(sampled, (s - p).norm());
        }
      const double d = (r.point - p).norm();
      EXPECT_LE(d, sampled + 1e-12);                  // never worse than any sample
      EXPECT_GE(d, sampled - edge / kSteps);          // and the samples are that dense
      // The region is the feature the point lies on.
      switch (r.region) {
        case TriangleRegion::VertexA: EXPECT_EQ(r.point, a); break;
        case TriangleRegion::VertexB: EXPECT_EQ(r.point, b); break;
        case TriangleRegion::VertexC: EXPECT_EQ(r.point, c); break;
        case TriangleRegion::EdgeAB: EXPECT_LT((r.point - a).cross(b - a).norm(), 1e-12); break;
        case TriangleRegion::EdgeBC: EXPECT_LT((r.point - b).cross(c - b).norm(), 1e-12); break;
        case TriangleRegion::EdgeCA: EXPECT_LT((r.point - c).cross(a - c).norm(), 1e-12); break;
        case TriangleRegion::Interior: break;
      }
      // The float instantiation (grid/) agrees to float rounding.
      const auto rf = closestPointOnTriangle<float>(p.cast<float>(), a.cast<float>(), b.cast<float>(), c.cast<float>());
      EXPECT_LT((rf.point.cast<double>() - r.point).norm(), 1e-4);
    }
  }
}

}  // namespace
}  // namespace nvd
