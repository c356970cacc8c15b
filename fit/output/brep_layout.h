#pragma once
// The evaluation layout read off a valid B-Rep solid (issue 11): its faces, grouped by the
// fitted surface each lies on (the arrangement can split one surface into several faces),
// sampled inside their exact trims at the ground truth's density; its edges between faces of
// different surfaces as the curves (edges inside one surface are splits, not curves; edges on
// one curve between the same two surfaces are one curve, as in the ground truth of
// primitives), at 1000 samples per unit length; and the vertices where two or more such
// curves meet. The
// same sampling as the ground truth's (cad/sample_surface.h, cad/sample_curve.h), so a
// perfect solid scores like the ground truth's own resampling. In user units.
#include <cstdint>

#include "core/frame.h"
#include "eval/evaluation_layout.h"
#include "fit/brep/build_solid.h"

namespace nvd::fit {

eval::EvaluationLayout brepLayout(const SolidResult& solid, const CanonicalFrame& frame, uint64_t seed);

}  // namespace nvd::fit
