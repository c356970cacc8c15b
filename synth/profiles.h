#pragma once
// Planar profiles swept into tools and bodies. Lines sweep into planes and circular arcs
// into cylinders, so prisms of these profiles keep the part analytic.
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt2d.hxx>
#include <vector>

namespace nvd::synth {

// Rectangle length x width (along the frame's X and Y, centred on its origin) with corners
// rounded by `cornerRadius`; cornerRadius = width/2 makes a slot (stadium).
TopoDS_Face roundedRectangle(const gp_Ax2& frame, double length, double width, double cornerRadius);

// Closed polygon through `corners` given in the frame's (X, Y) coordinates.
TopoDS_Face polygon(const gp_Ax2& frame, const std::vector<gp_Pnt2d>& corners);

// Sweeps `face` along the frame normal of that face by `height` (negative goes backwards).
TopoDS_Shape extrude(const TopoDS_Face& face, const gp_Vec& direction);

}  // namespace nvd::synth
