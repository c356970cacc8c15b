#pragma once
// Whether two ground-truth surfaces (or curves) lie on one geometric primitive: the same
// type and the same parameters within a tolerance, compared as the sets of points they
// describe rather than as parametrisations (a plane's normal, an axis, up to sign; a line's
// point anywhere on the other line; a cone by apex and semi-angle, not by its reference
// circle). Free-form ("Other") surfaces and curves are never the same: their parameters are
// not compared.
#include "cad/ground_truth.h"

namespace nvd::cad {

// Canonical units (bbox diagonal 1.6) and radians. CAD files write one surface's split faces
// from one definition, so their parameters agree to rounding (1e-10 relative in STEP);
// 1e-5 leaves room for files written with 6 significant digits and is far below any
// difference a designer draws on purpose (about 6e-6 of the part's diagonal).
constexpr double kSameGeometryDistance = 1e-5;
constexpr double kSameGeometryAngle = 1e-5;

bool onSameSurface(const GtSurface& a, const GtSurface& b);
bool onSameCurve(const GtCurve& a, const GtCurve& b);

}  // namespace nvd::cad
