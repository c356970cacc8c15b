#include "synth/profiles.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <algorithm>
#include <gp_Pln.hxx>
#include <cmath>

#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {

gp_Pnt inFrame(const gp_Ax2& frame, double x, double y) {
  return frame.Location()
      .Translated(x * gp_Vec(frame.XDirection()))
      .Translated(y * gp_Vec(frame.YDirection()));
}

}  // namespace

TopoDS_Face roundedRectangle(const gp_Ax2& frame, double length, double width, double cornerRadius) {
  const double hx = 0.5 * length, hy = 0.5 * width;
  const double r = std::clamp(cornerRadius, 0.0, std::min(hx, hy));
  if (r < 1e-6) {
    return polygon(frame, {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}});
  }
  // Walk counter-clockwise; straight runs shorter than ~0 are skipped (stadium ends).
  BRepBuilderAPI_MakeWire wire;
  const double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
  struct Corner { double cx, cy, sx, sy; };  // arc centre and its outward diagonal signs
  const Corner corners[4] = {{hx - r, -hy + r, 1, -1}, {hx - r, hy - r, 1, 1},
                             {-hx + r, hy - r, -1, 1}, {-hx + r, -hy + r, -1, -1}};
  auto addLine = [&](gp_Pnt a, gp_Pnt b) {
    if (a.Distance(b) > 1e-6) wire.Add(BRepBuilderAPI_MakeEdge(a, b).Edge());
  };
  for (int i = 0; i < 4; ++i) {
    const Corner& k = corners[i];
    // Arc from the end of the previous side to the start of the next side, counter-clockwise.
    gp_Pnt start, end;
    if (i == 0) { start = inFrame(frame, k.cx, -hy); end = inFrame(frame, hx, k.cy); }
    if (i == 1) { start = inFrame(frame, hx, k.cy); end = inFrame(frame, k.cx, hy); }
    if (i == 2) { start = inFrame(frame, k.cx, hy); end = inFrame(frame, -hx, k.cy); }
    if (i == 3) { start = inFrame(frame, -hx, k.cy); end = inFrame(frame, k.cx, -hy); }
    const gp_Pnt middle = inFrame(frame, k.cx + k.sx * r * c, k.cy + k.sy * r * s);
    wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(start, middle, end).Value()).Edge());
    const Corner& next = corners[(i + 1) % 4];
    gp_Pnt nextStart;
    if (i == 0) nextStart = inFrame(frame, hx, next.cy);
    if (i == 1) nextStart = inFrame(frame, next.cx, hy);
    if (i == 2) nextStart = inFrame(frame, -hx, next.cy);
    if (i == 3) nextStart = inFrame(frame, next.cx, -hy);
    addLine(end, nextStart);
  }
  if (!wire.IsDone()) throw GenerationFailed("rounded rectangle profile did not close");
  BRepBuilderAPI_MakeFace face(gp_Pln(frame.Location(), frame.Direction()), wire.Wire(), Standard_True);
  if (!face.IsDone()) throw GenerationFailed("rounded rectangle face failed");
  return face.Face();
}

TopoDS_Face polygon(const gp_Ax2& frame, const std::vector<gp_Pnt2d>& corners) {
  BRepBuilderAPI_MakePolygon outline;
  for (const gp_Pnt2d& p : corners) outline.Add(inFrame(frame, p.X(), p.Y()));
  outline.Close();
  if (!outline.IsDone()) throw GenerationFailed("polygon profile failed");
  BRepBuilderAPI_MakeFace face(outline.Wire(), Standard_True);
  if (!face.IsDone()) throw GenerationFailed("polygon face failed");
  return face.Face();
}

TopoDS_Shape extrude(const TopoDS_Face& face, const gp_Vec& direction) {
  BRepPrimAPI_MakePrism prism(face, direction);
  if (!prism.IsDone()) throw GenerationFailed("prism failed");
  return prism.Shape();
}

}  // namespace nvd::synth
