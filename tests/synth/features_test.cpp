// Feature tools and finishing, checked against hand-computed volumes and face kinds.
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <GProp_GProps.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <cmath>

#include "synth/cut_tools.h"
#include "synth/edge_selection.h"
#include "synth/holes.h"
#include "synth/part_check.h"
#include "synth/solid_builder.h"

using namespace nvd::synth;

namespace {
double volumeOf(const TopoDS_Shape& shape) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props);
  return props.Mass();
}
// 100 x 80 x 20 slab with its top face at z = 20.
TopoDS_Shape slab() { return BRepPrimAPI_MakeBox(gp_Pnt(-50, -40, 0), 100, 80, 20).Shape(); }
const gp_Dir kUp(0, 0, 1), kDown(0, 0, -1);
const gp_Ax2 kTopCentre(gp_Pnt(0, 0, 20), kUp, gp_Dir(1, 0, 0));
}  // namespace

TEST(SynthFeatures, ThroughHoleRemovesACylinder) {
  SolidBuilder part(slab());
  HoleSpec hole;
  hole.radius = 5;
  hole.depth = 20;
  ASSERT_TRUE(drillHoles(part, {gp_Pnt(0, 0, 20), gp_Pnt(20, 0, 20)}, kDown, hole));
  EXPECT_NEAR(volumeOf(part.shape()), 160000 - 2 * M_PI * 25 * 20, 1e-6 * 160000);
  const PartSummary s = summarizePart(part.shape());
  EXPECT_EQ(s.faces, 8);
  EXPECT_EQ(s.count(FaceKind::Cylinder), 2);
  EXPECT_TRUE(s.acceptable()) << s.rejectionReason();
}

TEST(SynthFeatures, CountersinkAddsA90DegreeCone) {
  SolidBuilder part(slab());
  HoleSpec hole;
  hole.kind = HoleKind::Countersink;
  hole.radius = 3;
  hole.depth = 20;
  hole.counterRadius = 6;
  ASSERT_TRUE(drillHoles(part, {gp_Pnt(0, 0, 20)}, kDown, hole));
  // Frustum from radius 6 at the surface to 3 at depth 3, then the bore.
  const double d = 3;
  const double removed = M_PI * d / 3 * (36 + 18 + 9) + M_PI * 9 * (20 - d);
  EXPECT_NEAR(volumeOf(part.shape()), 160000 - removed, 1e-6 * 160000);
  EXPECT_EQ(summarizePart(part.shape()).count(FaceKind::Cone), 1);
}

TEST(SynthFeatures, BlindHoleWithDrillPoint) {
  SolidBuilder part(slab());
  HoleSpec hole;
  hole.kind = HoleKind::Blind;
  hole.radius = 4;
  hole.depth = 10;
  ASSERT_TRUE(drillHoles(part, {gp_Pnt(0, 0, 20)}, kDown, hole));
  const double tip = 4 / std::tan(59.0 * M_PI / 180.0);
  EXPECT_NEAR(volumeOf(part.shape()), 160000 - M_PI * 16 * 10 - M_PI * 16 * tip / 3, 1e-6 * 160000);
  const PartSummary s = summarizePart(part.shape());
  EXPECT_EQ(s.count(FaceKind::Cone), 1);
  EXPECT_EQ(s.faces, 8);
}

TEST(SynthFeatures, SlotAndDimpleVolumes) {
  SolidBuilder part(slab());
  ASSERT_TRUE(part.cut(makeSlotTool(kTopCentre, 30, 10, 6)));
  const double slot = (30 - 10) * 10 * 6 + M_PI * 25 * 6;
  EXPECT_NEAR(volumeOf(part.shape()), 160000 - slot, 1e-6 * 160000);
  const gp_Ax2 elsewhere(gp_Pnt(30, 25, 20), kUp, gp_Dir(1, 0, 0));
  ASSERT_TRUE(part.cut(makeDimpleTool(elsewhere, 8, 3)));
  const double R = (64 + 9) / 6.0;  // cap sphere radius (a^2 + h^2) / 2h
  const double cap = M_PI * 9 * (3 * R - 3) / 3;
  EXPECT_NEAR(volumeOf(part.shape()), 160000 - slot - cap, 1e-6 * 160000);
  EXPECT_EQ(summarizePart(part.shape()).count(FaceKind::Sphere), 1);
}

TEST(SynthFeatures, RoundedVerticalEdgesBecomeCylinders) {
  SolidBuilder part(BRepPrimAPI_MakeBox(10, 20, 30).Shape());
  const auto edges = straightEdgesAlong(part.shape(), kUp);
  ASSERT_EQ(edges.size(), 4u);
  ASSERT_TRUE(part.round(edges, 2.0));
  const PartSummary s = summarizePart(part.shape());
  EXPECT_EQ(s.faces, 10);
  EXPECT_EQ(s.count(FaceKind::Cylinder), 4);
  EXPECT_NEAR(s.volume, 6000 - 4 * (4 - M_PI) * 30, 1e-6 * 6000);
}

TEST(SynthFeatures, ChamferedCircularEdgeBecomesACone) {
  SolidBuilder part(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), kUp), 10, 15).Shape());
  const auto top = circularEdgesAround(part.shape(), gp_Ax1(gp_Pnt(0, 0, 0), kUp),
                                       [](const gp_Pnt& p) { return std::abs(p.Z() - 15) < 1e-6; });
  ASSERT_EQ(top.size(), 1u);
  ASSERT_TRUE(part.chamfer(top, 2.0));
  const PartSummary s = summarizePart(part.shape());
  EXPECT_EQ(s.count(FaceKind::Cone), 1);
  // Pappus: the 2 x 2 triangle (area 2) revolves at centroid radius 10 - 2/3.
  EXPECT_NEAR(s.volume, M_PI * 100 * 15 - 2 * 2 * M_PI * (10 - 2.0 / 3), 1e-6 * 4700);
}

TEST(SynthFeatures, RoundedCircularEdgeBecomesATorus) {
  SolidBuilder part(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), kUp), 10, 15).Shape());
  const auto top = circularEdgesAround(part.shape(), gp_Ax1(gp_Pnt(0, 0, 0), kUp),
                                       [](const gp_Pnt& p) { return std::abs(p.Z() - 15) < 1e-6; });
  ASSERT_TRUE(part.round(top, 3.0));
  EXPECT_EQ(summarizePart(part.shape()).count(FaceKind::Torus), 1);
}

TEST(SynthFeatures, TopRimIsOneTangentChain) {
  SolidBuilder part(slab());
  ASSERT_TRUE(part.round(straightEdgesAlong(part.shape(), kUp), 8.0));
  const auto rim = outerBoundaryOfPlanarFace(part.shape(), kUp, gp_Pnt(0, 0, 20));
  EXPECT_EQ(rim.size(), 8u);  // four lines and four arcs
  ASSERT_TRUE(part.chamfer(rim, 2.0));
  const PartSummary s = summarizePart(part.shape());
  EXPECT_EQ(s.count(FaceKind::Cone), 4);
  EXPECT_TRUE(s.acceptable()) << s.rejectionReason();
}

TEST(SynthFeatures, AFeatureThatSplitsThePartIsDropped) {
  SolidBuilder part(slab());
  const double before = volumeOf(part.shape());
  // A slab tool 10 wide cutting through the whole height separates the plate in two.
  const gp_Ax2 side(gp_Pnt(0, 40, 10), gp_Dir(0, 1, 0), gp_Dir(0, 0, 1));
  EXPECT_FALSE(part.cut(makeSlabTool(side, 40, 10, 80)));
  EXPECT_EQ(part.droppedFeatures(), 1);
  EXPECT_DOUBLE_EQ(volumeOf(part.shape()), before);
}

TEST(SynthFeatures, ABlendThatNeedsBSplinesIsDropped) {
  // A round on the saddle edge where two perpendicular cylinders meet is a B-spline surface.
  SolidBuilder part(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -30), kUp), 10, 60).Shape());
  ASSERT_TRUE(part.fuse(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), 6, 30).Shape()));
  const auto saddle = selectEdges(part.shape(), [](const EdgeInfo& e) {
    return !e.isLine && !e.isCircle && e.between(FaceKind::Cylinder, FaceKind::Cylinder);
  });
  ASSERT_FALSE(saddle.empty());
  // OCC itself builds this round; it is the B-spline face that makes the builder refuse it.
  BRepFilletAPI_MakeFillet raw(part.shape());
  for (const TopoDS_Edge& e : saddle) raw.Add(2.0, e);
  raw.Build();
  ASSERT_TRUE(raw.IsDone());
  EXPECT_GT(summarizePart(raw.Shape()).count(FaceKind::Other), 0);
  const int facesBefore = part.faceCount();
  EXPECT_FALSE(part.round(saddle, 2.0));
  EXPECT_EQ(part.faceCount(), facesBefore);
  EXPECT_TRUE(summarizePart(part.shape()).onlyAnalyticFaces());
}
