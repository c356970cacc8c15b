// Trimming a conic: the points' angles split the circle of parameters into gaps; the arc the
// points occupy is everything but the largest gap (any other choice leaves out a point or
// covers more). Sorting the angles and including the wrap-around gap from the last angle
// back to the first (+ 2 pi) finds it in O(n log n). If even the largest gap is small the
// points go all the way round and the curve is closed: a sampling gap, not a trim.
#include "fit/cells/trim_curve.h"

#include <Eigen/Geometry>  // Vec3d::cross, used by Curve::yDirection
#include <algorithm>

namespace nvd::fit {

void trimCurveToPoints(Curve& c, const std::vector<Vec3d>& points, double closed_gap) {
  if (points.empty()) return;
  std::vector<double> parameters;
  parameters.reserve(points.size());
  for (const Vec3d& p : points) parameters.push_back(curveParameter(c, p));
  const auto [lowest, highest] = std::minmax_element(parameters.begin(), parameters.end());
  if (c.type != CurveType::Circle && c.type != CurveType::Ellipse) {
    c.first = *lowest;
    c.last = *highest;
    return;
  }
  constexpr double kTwoPi = 2.0 * M_PI;
  std::sort(parameters.begin(), parameters.end());
  // The wrap-around gap: from the largest angle to the smallest one, once round.
  double largest_gap = parameters.front() + kTwoPi - parameters.back();
  double arc_first = parameters.front(), arc_last = parameters.back();
  for (size_t i = 0; i + 1 < parameters.size(); ++i) {
    const double gap = parameters[i + 1] - parameters[i];
    if (gap > largest_gap) {
      largest_gap = gap;
      arc_first = parameters[i + 1];
      arc_last = parameters[i] + kTwoPi;
    }
  }
  if (largest_gap < closed_gap) {
    c.first = 0.0;
    c.last = kTwoPi;
    return;
  }
  c.first = arc_first;
  c.last = arc_last;
}

}  // namespace nvd::fit
