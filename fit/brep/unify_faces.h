#pragma once
// Faces of one surface merged into one (ShapeUpgrade_UnifySameDomain), with a time limit: it
// runs in a child process (fit/brep/shape_job_in_child.h) killed at the limit. via_step: the child first writes the shape as STEP and reads it back,
// which rebuilds every edge's pcurves and tolerances as a CAD import does; on the
// arrangement's split faces that often turns a unify whose result fails the check into one
// that passes (measured on a synthetic part: 55 faces -> 25, the CAD part has 28).
// nullopt, with `why` set: it failed, crashed or ran out of time. The caller checks the result.
#include <optional>
#include <string>

#include <TopoDS_Shape.hxx>

namespace nvd::fit {

std::optional<TopoDS_Shape> unifyFacesWithTimeLimit(const TopoDS_Shape& shape, double seconds, std::string& why,
                                                    bool via_step = false);

}  // namespace nvd::fit
