#pragma once
// fit/ primitives as OpenCASCADE geometry and back. Infinite surfaces (plane, cylinder,
// cone) are bounded to a box well beyond the grid cube [-1,1]^3 so that OCC's general
// intersection, which walks bounded patches, can handle them; the analytic pairs are still
// recognised through the bounds (GeomAdaptor sees the basis surface).
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <optional>

#include <vector>

#include "fit/primitives/curve.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

Handle(Geom_Surface) toOccSurface(const Surface& s);
Handle(Geom_Surface) toBoundedOccSurface(const Surface& s);
// The surface bounded to the parameter range its support points project to, widened by
// `margin` (a length) on each side: a plane's rectangle, a cylinder's or cone's axial range
// (whole around, a cone never past its apex). Spheres and tori, and an empty support, give
// toBoundedOccSurface.
Handle(Geom_Surface) toLocalOccSurface(const Surface& s, const std::vector<Vec3d>& support, double margin);

// A Curve for an OCC curve restricted to [first, last] (infinite ranges are clipped to the
// part of the curve inside the cube [-limit, limit]^3). Lines, circles and ellipses keep
// their type; anything else becomes a polyline (`Other`) sampled every `step`. nullopt when
// nothing of it lies inside the cube.
std::optional<Curve> fromOccCurve(const Handle(Geom_Curve)& curve, double first, double last, double step,
                                  double limit = 1.2);

Handle(Geom_Curve) toOccCurve(const Curve& c);  // untrimmed (Other: a polyline B-spline)

}  // namespace nvd::fit
