#pragma once
// Shapes built in the tests with OpenCASCADE's primitive and fillet makers.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

namespace nvd::cad::test {

inline TopoDS_Shape makeBox(double dx, double dy, double dz) { return BRepPrimAPI_MakeBox(dx, dy, dz).Shape(); }

inline TopoDS_Shape makeCylinder(double radius, double height) {
  return BRepPrimAPI_MakeCylinder(radius, height).Shape();
}

// A box with every edge rounded by `radius`: 6 planes, 12 cylinders, 8 corner blends.
inline TopoDS_Shape makeFilletedBox(double size, double radius) {
  const TopoDS_Shape box = makeBox(size, size, size);
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) fillet.Add(radius, TopoDS::Edge(ex.Current()));
  fillet.Build();
  return fillet.Shape();
}

// A cylinder (radius 1, height 1.5) with a coaxial through hole of radius 0.45: 2 planes,
// 2 cylinders, the inner one facing the hole.
inline TopoDS_Shape makeCylinderWithHole() {
  const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(1.0, 1.5).Shape();
  const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -0.1), gp_Dir(0, 0, 1)), 0.45, 1.7).Shape();
  return BRepAlgoAPI_Cut(outer, hole).Shape();
}

}  // namespace nvd::cad::test
