#pragma once
// Material-removing tools other than drilled holes: pockets, slots, spherical dimples,
// flats. Each is given a frame on the part's surface whose Z axis points out of the part
// and whose X axis is the feature's long direction.
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>

namespace nvd::synth {

// Rectangular pocket `depth` deep with vertical corners rounded by cornerRadius (0 = sharp).
TopoDS_Shape makePocketTool(const gp_Ax2& surfaceFrame, double length, double width, double depth,
                            double cornerRadius);

// Slot with round ends: `length` end to end, `width` wide, `depth` deep.
TopoDS_Shape makeSlotTool(const gp_Ax2& surfaceFrame, double length, double width, double depth);

// Spherical cap removed from the surface: `mouthRadius` at the surface, `depth` deep.
TopoDS_Shape makeDimpleTool(const gp_Ax2& surfaceFrame, double mouthRadius, double depth);

// Everything beyond the plane `depth` below the surface within a length x width rectangle
// centred on the frame (used for wrench flats and D-cuts).
TopoDS_Shape makeSlabTool(const gp_Ax2& surfaceFrame, double length, double width, double depth);

}  // namespace nvd::synth
