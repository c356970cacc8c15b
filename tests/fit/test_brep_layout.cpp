// fit/output/brep_layout: the layout read off a solid is per primitive, like the ground truth
// of primitives: faces of one fitted surface are one surface, edges inside one surface are no
// curve, and the edges on one curve between the same two surfaces are one curve (a circle the
// arrangement split into arcs), so no vertex sits where its arcs meet.
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <cmath>

#include "fit/output/brep_layout.h"

namespace nvd::fit {
namespace {

// A cylinder (radius 0.5, z in [-0.5, 0.5]) fused from two half cylinders: its side, top and
// bottom are two faces each, its rims two arcs each.
SolidResult cylinderOfTwoHalves() {
  const gp_Ax2 front(gp_Pnt(0, 0, -0.5), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0));
  const gp_Ax2 back(gp_Pnt(0, 0, -0.5), gp_Dir(0, 0, 1), gp_Dir(-1, 0, 0));
  BRepAlgoAPI_Fuse fuse(BRepPrimAPI_MakeCylinder(front, 0.5, 1.0, M_PI).Shape(),
                        BRepPrimAPI_MakeCylinder(back, 0.5, 1.0, M_PI).Shape());
  SolidResult solid;
  solid.shape = fuse.Shape();
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid.shape, TopAbs_FACE, faces);
  for (int f = 1; f <= faces.Extent(); ++f) {
    const BRepAdaptor_Surface s(TopoDS::Face(faces(f)));
    if (s.GetType() == GeomAbs_Cylinder) {
      solid.face_surfaces.push_back(0);
    } else {
      const double z = s.Plane().Location().Z();
      solid.face_surfaces.push_back(z > 0 ? 1 : 2);
    }
  }
  return solid;
}

TEST(BRepLayout, ArcsOfOneCircleAreOneCurve) {
  const SolidResult solid = cylinderOfTwoHalves();
  ASSERT_EQ(solid.face_surfaces.size(), 6u);  // the fuse kept the halves' faces
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(solid.shape, TopAbs_EDGE, edges);
  int arcs = 0;
  for (int e = 1; e <= edges.Extent(); ++e) arcs += BRepAdaptor_Curve(TopoDS::Edge(edges(e))).GetType() == GeomAbs_Circle;
  ASSERT_EQ(arcs, 4);  // and the halves' rims: per edge, four curves
  const eval::EvaluationLayout layout = brepLayout(solid, CanonicalFrame{}, 7);
  EXPECT_EQ(layout.surfaces.size(), 3u);
  ASSERT_EQ(layout.curves.size(), 2u);  // the two rims, not four arcs
  EXPECT_TRUE(layout.vertices.empty());  // the arcs' joints are no vertices
  EXPECT_EQ(layout.fe.size(), 4u);
  for (const auto& rim : layout.curves) {
    ASSERT_FALSE(rim.empty());
    // All the way round: samples on both sides of the plane x = 0.
    int left = 0, right = 0;
    for (const Vec3f& p : rim) (p.x() < 0 ? left : right) += 1;
    EXPECT_GT(left, 100);
    EXPECT_GT(right, 100);
    EXPECT_NEAR(std::abs(rim.front().z()), 0.5, 1e-6);
  }
}

}  // namespace
}  // namespace nvd::fit
