// Uniform sampling by arc length: draw an arc length s uniformly in [0, L] and map it back
// through the inverse of the cumulative length s(t). Lines and circles have constant speed,
// so t itself is uniform. An ellipse's speed varies, so s(t) is tabulated on fine panels
// (each panel's length computed exactly by curveLength) and inverted piecewise linearly: the
// density is then exact panel by panel and only redistributed within a panel of 1/1024 of
// the range. A polyline is tabulated at its sample indices, where it is exactly linear.
#include "fit/output/sample_curve_points.h"

#include <Eigen/Geometry>  // Vec3d::cross, used by Curve::yDirection
#include <algorithm>
#include <cmath>

namespace nvd::fit {
namespace {

// Panel breakpoints over [first, last] where arc length is (close to) linear in t.
std::vector<double> panelBreakpoints(const Curve& c) {
  std::vector<double> breaks;
  const double lo = std::min(c.first, c.last), hi = std::max(c.first, c.last);
  if (c.type == CurveType::Other) {
    breaks.push_back(lo);
    for (double k = std::floor(lo) + 1.0; k < hi; k += 1.0) breaks.push_back(k);
    breaks.push_back(hi);
    return breaks;
  }
  const int panels = c.type == CurveType::Ellipse ? 1024 : 1;
  for (int i = 0; i <= panels; ++i) breaks.push_back(i == panels ? hi : lo + (hi - lo) * i / panels);
  return breaks;
}

}  // namespace

std::vector<Vec3d> sampleCurve(const Curve& c, double density, std::mt19937& rng) {
  const double length = curveLength(c);
  const double wanted = std::ceil(density * length);
  const size_t count = (wanted >= 1.0 && std::isfinite(wanted)) ? size_t(wanted) : 1;
  std::vector<Vec3d> samples;
  samples.reserve(count);
  if (!(length > 0.0)) {
    samples.push_back(curvePoint(c, c.first));
    return samples;
  }
  const std::vector<double> breaks = panelBreakpoints(c);
  std::vector<double> cumulative(breaks.size(), 0.0);
  for (size_t i = 1; i < breaks.size(); ++i) {
    Curve panel = c;
    panel.first = breaks[i - 1];
    panel.last = breaks[i];
    cumulative[i] = cumulative[i - 1] + curveLength(panel);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (size_t k = 0; k < count; ++k) {
    const double s = unit(rng) * cumulative.back();
    const size_t panel = std::clamp<size_t>(
        size_t(std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin()), 1, breaks.size() - 1);
    const double panel_length = cumulative[panel] - cumulative[panel - 1];
    const double fraction = panel_length > 0.0 ? (s - cumulative[panel - 1]) / panel_length : 0.0;
    const double t = breaks[panel - 1] + std::clamp(fraction, 0.0, 1.0) * (breaks[panel] - breaks[panel - 1]);
    samples.push_back(curvePoint(c, t));
  }
  return samples;
}

}  // namespace nvd::fit
