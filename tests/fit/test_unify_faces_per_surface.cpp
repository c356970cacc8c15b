// fit/brep/unify_faces_per_surface.h: a box cut in two and fused back keeps its four side faces
// split in two, each pair on the box's own surface; merging surface by surface gives the
// box's 6 faces, valid, with the same volume. A solid with a void keeps both shells; a part of
// two bodies stays two solids.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <gp_Pln.hxx>
#include <gtest/gtest.h>

#include "fit/brep/shape_measures.h"
#include "fit/brep/unify_faces_per_surface.h"

namespace nvd::fit {
namespace {

// The box [0,1]x[0,0.4]x[0,0.3] split at x = 0.5 and fused back without unifying: its four
// faces that cross x = 0.5 stay in two pieces on their original surfaces (10 faces).
TopoDS_Shape splitBox(const TopoDS_Shape& box) {
  BRepAlgoAPI_Splitter splitter;
  TopTools_ListOfShape arguments, tools;
  arguments.Append(box);
  tools.Append(BRepBuilderAPI_MakeFace(gp_Pln(gp_Pnt(0.5, 0, 0), gp_Dir(1, 0, 0)), -5, 5, -5, 5).Shape());
  splitter.SetArguments(arguments);
  splitter.SetTools(tools);
  splitter.Build();
  TopoDS_Shape halves[2];
  int n = 0;
  for (TopExp_Explorer e(splitter.Shape(), TopAbs_SOLID); e.More() && n < 2; e.Next()) halves[n++] = e.Current();
  EXPECT_EQ(n, 2);
  BRepAlgoAPI_Fuse fuse(halves[0], halves[1]);
  TopExp_Explorer solid(fuse.Shape(), TopAbs_SOLID);
  return solid.Current();
}

TEST(UnifyFacesPerSurface, SplitBoxBecomesSixFaces) {
  const TopoDS_Shape split = splitBox(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(1.0, 0.4, 0.3)).Shape());
  ASSERT_EQ(countOf(split, TopAbs_FACE), 10);
  std::string why;
  const auto r = unifyFacesPerSurface(split, 10.0, 30.0, why);
  ASSERT_TRUE(r) << why;
  EXPECT_EQ(r->groups, 4);
  EXPECT_EQ(r->merged, 4);
  EXPECT_EQ(r->left_out, 0);
  EXPECT_EQ(r->refused, 0);
  EXPECT_EQ(r->faces_before, 10);
  EXPECT_EQ(r->faces_after, 6);
  EXPECT_EQ(countOf(r->shape, TopAbs_FACE), 6);
  EXPECT_TRUE(BRepCheck_Analyzer(r->shape).IsValid());
  EXPECT_NEAR(volumeOf(r->shape), 0.12, 1e-9);
}

TEST(UnifyFacesPerSurface, VoidKeepsItsShell) {
  const TopoDS_Shape outer = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(1.0, 0.4, 0.3)).Shape();
  const TopoDS_Shape hollow =
      BRepAlgoAPI_Cut(splitBox(outer), BRepPrimAPI_MakeBox(gp_Pnt(0.1, 0.1, 0.1), gp_Pnt(0.3, 0.3, 0.2)).Shape()).Shape();
  TopExp_Explorer solid(hollow, TopAbs_SOLID);
  ASSERT_TRUE(solid.More());
  ASSERT_EQ(countOf(solid.Current(), TopAbs_SHELL), 2);
  std::string why;
  const auto r = unifyFacesPerSurface(solid.Current(), 10.0, 30.0, why);
  ASSERT_TRUE(r) << why;
  EXPECT_EQ(r->faces_after, 12);
  EXPECT_EQ(countOf(r->shape, TopAbs_SHELL), 2);
  EXPECT_TRUE(BRepCheck_Analyzer(r->shape).IsValid());
  EXPECT_NEAR(volumeOf(r->shape), 0.12 - 0.2 * 0.2 * 0.1, 1e-9);
}

TEST(UnifyFacesPerSurface, TwoBodiesStayTwoSolids) {
  BRep_Builder builder;
  TopoDS_Compound bodies;
  builder.MakeCompound(bodies);
  builder.Add(bodies, splitBox(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(1.0, 0.4, 0.3)).Shape()));
  builder.Add(bodies, splitBox(BRepPrimAPI_MakeBox(gp_Pnt(0, 1, 0), gp_Pnt(1.0, 1.4, 0.3)).Shape()));
  ASSERT_EQ(countOf(bodies, TopAbs_FACE), 20);
  std::string why;
  const auto r = unifyFacesPerSurface(bodies, 10.0, 30.0, why);
  ASSERT_TRUE(r) << why;
  EXPECT_EQ(r->faces_after, 12);
  EXPECT_EQ(countOf(r->shape, TopAbs_SOLID), 2);
  EXPECT_TRUE(BRepCheck_Analyzer(r->shape).IsValid());
  EXPECT_NEAR(volumeOf(r->shape), 0.24, 1e-9);
}

}  // namespace
}  // namespace nvd::fit
