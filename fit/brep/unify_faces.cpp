#include "fit/brep/unify_faces.h"

#include <ShapeUpgrade_UnifySameDomain.hxx>

#include "fit/brep/shape_job_in_child.h"
#include "fit/brep/step_round_trip.h"

namespace nvd::fit {

std::optional<TopoDS_Shape> unifyFacesWithTimeLimit(const TopoDS_Shape& shape, double seconds, std::string& why,
                                                    bool via_step) {
  const ShapeJobResult r = runShapeJobInChild(
      [&](const std::function<void(char)>&) -> std::optional<TopoDS_Shape> {
        TopoDS_Shape input = shape;
        if (via_step) {
          const std::optional<TopoDS_Shape> read = stepRoundTrip(shape);
          if (!read) return std::nullopt;
          input = *read;
        }
        ShapeUpgrade_UnifySameDomain unify(input, Standard_True, Standard_True, Standard_False);
        unify.Build();
        return unify.Shape();
      },
      seconds, seconds);
  if (!r.shape) why = r.why;
  return r.shape;
}

}  // namespace nvd::fit
