#pragma once
// Shapes built in the tests with OpenCASCADE's primitive and fillet makers.
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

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

}  // namespace nvd::cad::test
