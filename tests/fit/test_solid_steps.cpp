// The steps of fit::buildSolid on their own (fit/brep/build_solid.h): the minimum cut, the surfaces
// kept once and snapped, the cells' labelling.
#include <gtest/gtest.h>

#include "fit/brep/max_flow.h"
#include "fit/brep/solid_labels.h"
#include "fit/brep/solid_snap.h"

namespace nvd::fit {
namespace {

Surface plane(const Vec3d& location, const Vec3d& normal) {
  Surface s;
  s.type = SurfaceType::Plane;
  s.location = location;
  s.axis = normal.normalized();
  orthonormalizeFrame(s);
  return s;
}

Surface cylinder(const Vec3d& location, const Vec3d& axis, double radius) {
  Surface s;
  s.type = SurfaceType::Cylinder;
  s.location = location;
  s.axis = axis.normalized();
  s.radius = radius;
  orthonormalizeFrame(s);
  return s;
}

TEST(MaxFlow, CutIsTheBottleneckAndItsSourceSide) {
  // s -> a (3), s -> b (2), a -> b (1), a -> t (1), b -> t (4): max flow 4 = cut {s->b? no}.
  MaxFlow flow(4);
  const int s = 0, a = 1, b = 2, t = 3;
  flow.add(s, a, 3, 0);
  flow.add(s, b, 2, 0);
  flow.add(a, b, 1, 0);
  flow.add(a, t, 1, 0);
  flow.add(b, t, 4, 0);
  EXPECT_DOUBLE_EQ(flow.run(s, t), 4.0);
  const std::vector<bool> side = flow.sourceSide(s);
  // The saturated edges are a->t, a->b and s->b: only s and a stay with the source.
  EXPECT_TRUE(side[s]);
  EXPECT_TRUE(side[a]);
  EXPECT_FALSE(side[b]);
  EXPECT_FALSE(side[t]);
}

TEST(DistinctSurfaces, NearIdenticalSurfacesAreKeptOnceWithTheGroupsSupport) {
  const Surface p = plane(Vec3d(0, 0, 0), Vec3d(0, 0, 1));
  Surface q = plane(Vec3d(0, 0, 1e-4), Vec3d(0, 0, 1));  // the same plane, a hair above
  Surface other;
  other.type = SurfaceType::Other;
  const Surface r = plane(Vec3d(0, 0, 0.5), Vec3d(0, 0, 1));
  const std::vector<std::vector<Vec3d>> supports = {{Vec3d(0, 0, 0)}, {}, {Vec3d(1, 0, 0)}, {Vec3d(0, 1, 0.5)}};
  const DistinctSurfaces d = distinctSurfaces({p, other, q, r}, supports, 1e-3);
  ASSERT_EQ(d.surfaces.size(), 2u);
  EXPECT_EQ(d.input_index, (std::vector<int>{0, 3}));
  EXPECT_EQ(d.duplicates, 1);
  EXPECT_EQ(d.support[0].size(), 2u);  // p's and q's
  EXPECT_EQ(d.support[1].size(), 1u);
  // A part without support leaves its group unrestricted.
  const DistinctSurfaces open = distinctSurfaces({p, q}, {{Vec3d(0, 0, 0)}}, 1e-3);
  ASSERT_EQ(open.surfaces.size(), 1u);
  EXPECT_TRUE(open.support[0].empty());
}

TEST(SnapTangencies, CylinderNearAPlaneTouchesItExactly) {
  const Surface floor = plane(Vec3d(0, 0, 0), Vec3d(0, 0, 1));
  // Axis along x, 0.003 too high above the floor for radius 0.2.
  std::vector<Surface> s = {floor, cylinder(Vec3d(0, 0, 0.203), Vec3d(1, 0, 1e-3), 0.2)};
  EXPECT_EQ(snapTangencies(s, 0.01, 0.02), 1);
  EXPECT_NEAR(s[1].axis.dot(floor.axis), 0.0, 1e-12);  // parallel to the plane
  EXPECT_NEAR(floor.axis.dot(s[1].location - floor.location), 0.2, 1e-12);  // at its radius
  EXPECT_EQ(s[0].location, floor.location);  // planes never move
  // Beyond the tolerance nothing moves.
  std::vector<Surface> far = {floor, cylinder(Vec3d(0, 0, 0.25), Vec3d(1, 0, 0), 0.2)};
  EXPECT_EQ(snapTangencies(far, 0.01, 0.02), 0);
}

TEST(MinimumCutLabels, VotesDecideAndTheAreaTermDecidesTheRest) {
  // Three cells in a row: 0 voted inside, 2 voted outside, 1 without votes between them. Its
  // face towards 0 is larger than its face towards 2, so it goes with 0 (inside).
  Arrangement a;
  a.cells.resize(3);
  a.cells[0].vote_in = 10;
  a.cells[2].vote_out = 10;
  FaceCosts costs;
  costs.penalty[{0, 1}] = 2.0;
  costs.penalty[{1, 2}] = 1.0;
  int unlabelled = 0;
  const std::vector<bool> inside = minimumCutLabels(a, costs, 0.05, unlabelled);
  EXPECT_EQ(inside, (std::vector<bool>{true, true, false}));
  EXPECT_EQ(unlabelled, 1);
  // A cell on the box pays its box area as boundary: the same middle cell, mostly on the box,
  // is outside.
  a.cells[1].box_area = 100;
  unlabelled = 0;
  EXPECT_EQ(minimumCutLabels(a, costs, 0.05, unlabelled), (std::vector<bool>{true, false, false}));
}

}  // namespace
}  // namespace nvd::fit
