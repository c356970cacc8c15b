#pragma once
// The mean of a point set and its RMS distance from a centre: the shift and scale to the
// centred, unit-RMS coordinates in which the fitters' algebraic moment matrices are well
// conditioned at any position and size. Templates so that 2-D and 3-D points share them;
// both accumulate in the points' order, so a caller's sums are exactly those it wrote out.
#include <cmath>
#include <vector>

namespace nvd::fit {

// The mean of `points` (Eigen fixed-size vectors); not finite for no points.
template <class Point>
Point centroidOf(const std::vector<Point>& points) {
  Point mean = Point::Zero();
  for (const Point& p : points) mean += p;
  mean /= double(points.size());
  return mean;
}

// sqrt(mean |p - centre|^2) over `points`.
template <class Point>
double rmsDistanceFrom(const std::vector<Point>& points, const Point& centre) {
  double sum_squared = 0.0;
  for (const Point& p : points) sum_squared += (p - centre).squaredNorm();
  return std::sqrt(sum_squared / double(points.size()));
}

}  // namespace nvd::fit
