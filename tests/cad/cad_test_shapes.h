#pragma once
// Shapes built in the tests with OpenCASCADE's primitive and fillet makers.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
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

// A cylinder (radius 1, height 1.5) as CAD systems that split periodic faces store it: two
// half cylinders fused, so the lateral face is two half faces (seams at x = +-1 become edges
// between them) and each end disk two half disks. One cylinder, two planes, two circles.
inline TopoDS_Shape makeSplitCylinder() {
  const TopoDS_Shape front = BRepPrimAPI_MakeCylinder(1.0, 1.5, M_PI).Shape();
  const TopoDS_Shape back =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(-1, 0, 0)), 1.0, 1.5, M_PI).Shape();
  return BRepAlgoAPI_Fuse(front, back).Shape();
}

// A 2 x 1 x 1 box whose top face (z = 1) is split in two by an edge across it at x = 1.
inline TopoDS_Shape makeBoxWithSplitTop() {
  const TopoDS_Shape box = makeBox(2, 1, 1);
  TopTools_ListOfShape arguments, tools;
  arguments.Append(box);
  tools.Append(BRepBuilderAPI_MakeEdge(gp_Pnt(1, 0, 1), gp_Pnt(1, 1, 1)).Edge());
  BRepAlgoAPI_Splitter splitter;
  splitter.SetArguments(arguments);
  splitter.SetTools(tools);
  splitter.Build();
  return splitter.Shape();
}

// A 3 x 1 x 1 block with a slot 1 wide and 0.5 deep across its top: the top is two disjoint
// faces on one plane (x < 1 and x > 2).
inline TopoDS_Shape makeSlottedBlock() {
  const TopoDS_Shape slot = BRepPrimAPI_MakeBox(gp_Pnt(1, -0.5, 0.5), 1.0, 2.0, 1.0).Shape();
  return BRepAlgoAPI_Cut(makeBox(3, 1, 1), slot).Shape();
}

}  // namespace nvd::cad::test
