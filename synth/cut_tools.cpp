#include "synth/cut_tools.h"

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <algorithm>

#include "synth/profiles.h"

namespace nvd::synth {
namespace {
constexpr double kOvershoot = 0.5;

gp_Ax2 shifted(const gp_Ax2& frame, double alongNormal) {
  gp_Ax2 moved = frame;
  moved.Translate(alongNormal * gp_Vec(frame.Direction()));
  return moved;
}
}  // namespace

TopoDS_Shape makePocketTool(const gp_Ax2& surfaceFrame, double length, double width, double depth,
                            double cornerRadius) {
  const TopoDS_Face floor = roundedRectangle(shifted(surfaceFrame, -depth), length, width, cornerRadius);
  return extrude(floor, (depth + kOvershoot) * gp_Vec(surfaceFrame.Direction()));
}

TopoDS_Shape makeSlotTool(const gp_Ax2& surfaceFrame, double length, double width, double depth) {
  return makePocketTool(surfaceFrame, std::max(length, width * 1.05), width, depth, 0.5 * width);
}

TopoDS_Shape makeDimpleTool(const gp_Ax2& surfaceFrame, double mouthRadius, double depth) {
  // Cap of height h and mouth radius a lies on a sphere of radius (a^2 + h^2) / 2h.
  const double radius = (mouthRadius * mouthRadius + depth * depth) / (2 * depth);
  const gp_Pnt centre =
      surfaceFrame.Location().Translated((radius - depth) * gp_Vec(surfaceFrame.Direction()));
  return BRepPrimAPI_MakeSphere(centre, radius).Shape();
}

TopoDS_Shape makeSlabTool(const gp_Ax2& surfaceFrame, double length, double width, double depth) {
  gp_Ax2 corner = shifted(surfaceFrame, -depth);
  corner.Translate(-0.5 * length * gp_Vec(surfaceFrame.XDirection()) -
                   0.5 * width * gp_Vec(surfaceFrame.YDirection()));
  return BRepPrimAPI_MakeBox(corner, length, width, depth + width).Shape();
}

}  // namespace nvd::synth
