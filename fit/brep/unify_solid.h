#pragma once
// The faces of one surface merged in a checked solid (fit/brep/build_solid.h, step 6): kept only
// when the solid still checks with the same volume; what was done goes into `note`.
#include <TopoDS_Shape.hxx>
#include <string>

#include "fit/brep/build_solid.h"

namespace nvd::fit {

// Step 6, surface by surface: each surface's split faces merged on their own, kept when the
// solid still checks with the same volume. Returns whether OCC stalled on a surface's group.
bool unifyEachSurface(TopoDS_Shape& solid, SolidCheck& check, const SolidOptions& o, SolidResult& result,
                      std::string& note);

// Step 6 over the whole solid, which also joins split edges: one attempt on the solid as built;
// when that fails, one on its STEP round trip. Skipped where a surface's group stalled (the
// whole solid stalls on it too: the shipped flange spent its 10 s there and merged nothing).
void unifyWholeSolid(TopoDS_Shape& solid, SolidCheck& check, const SolidOptions& o, bool group_stalled,
                     SolidResult& result, std::string& note);

}  // namespace nvd::fit
