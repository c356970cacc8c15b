#include "fit/topology/intersect_surfaces.h"

#include <GeomAPI_IntSS.hxx>
#include <Standard_Failure.hxx>

#include "fit/topology/occ_geometry.h"

namespace nvd::fit {

std::vector<Curve> intersectSurfaces(const Surface& a, const Surface& b, double step) {
  std::vector<Curve> out;
  try {
    GeomAPI_IntSS intersection(toBoundedOccSurface(a), toBoundedOccSurface(b), 1e-7);
    if (!intersection.IsDone()) return out;
    for (int i = 1; i <= intersection.NbLines(); ++i) {
      const Handle(Geom_Curve) line = intersection.Line(i);
      if (line.IsNull()) continue;
      if (auto c = fromOccCurve(line, line->FirstParameter(), line->LastParameter(), step)) out.push_back(*c);
    }
  } catch (const Standard_Failure&) {
    // OCC gives up on some near-degenerate pairs; the common-boundary fallback covers them.
  }
  return out;
}

}  // namespace nvd::fit
