#pragma once
// The parameter range of a curve that its points cover.
#include <cmath>
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/curve.h"

namespace nvd::fit {

// Sets c.first / c.last to the range of the points' curve parameters (curveParameter).
// Line and Other: [min t, max t]. Circle and ellipse: the smallest arc containing every
// point's angle, i.e. the complement of the largest angular gap between them; when that gap
// is below `closed_gap` (radians) the curve is closed, [0, 2 pi). A conic's range has
// first in [0, 2 pi) and first < last <= first + 2 pi, so an arc across t = 0 has
// last > 2 pi. With no points c is unchanged; points that all share one parameter give
// first == last.
void trimCurveToPoints(Curve& c, const std::vector<Vec3d>& points, double closed_gap = 20.0 * M_PI / 180.0);

}  // namespace nvd::fit
