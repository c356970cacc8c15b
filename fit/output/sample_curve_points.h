#pragma once
// Random points on a trimmed curve, uniform by arc length.
#include <random>
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/curve.h"

namespace nvd::fit {

// ceil(density * curveLength(c)) points (at least 1), each curvePoint(c, t) for a t in
// [c.first, c.last] drawn so that the points are uniform in arc length (the evaluation
// layout samples 1000 per unit length). A zero-length curve gives its one point at c.first.
std::vector<Vec3d> sampleCurve(const Curve& c, double density, std::mt19937& rng);

}  // namespace nvd::fit
