#pragma once
// Surfaces that are one primitive fitted apart become one: two coplanar faces on either side of
// a slot, the halves of a hole's cylinder cut by a cross hole, a residue patch beside the face
// it belongs to, or, on a noisy scan, a face split into cells by the noise. Adjacency does not
// matter (mergeAdjacent has merged what touches); what matters is that the larger surface
// explains the smaller one's own points as well as the smaller one's own fit does, within the
// fit's tolerances (fit/fit_tolerances.h): the same rule mergeAdjacent applies to a union.
// The larger keeps its surface, so a chain of merges cannot drift.
#include <vector>

#include "fit/primitives/fit_tolerances.h"
#include "fit/reconstruct_stages.h"

namespace nvd::fit {

// Merges in place (the absorbed instances die, their seeds and cells move); the number merged.
int mergeCoincidentSurfaces(std::vector<SurfaceInstance>& instances, const SupportPoints& support,
                            const FitTolerances& tol);

}  // namespace nvd::fit
