#include "fit/cells/regularize.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "fit/cells/fit_cell.h"
#include "fit/primitives/fit_circle.h"

namespace nvd::fit {

namespace {

bool hasDirection(SurfaceType t) { return t != SurfaceType::Sphere && t != SurfaceType::Other; }

// The surface with its axis set to `axis`, refit where the type allows it.
Surface withAxis(const Surface& s, const Vec3d& axis, const FitPoints& support) {
  Surface out = s;
  const Vec3d a = s.axis.dot(axis) < 0 ? Vec3d(-axis) : axis;
  out.axis = a;
  orthonormalizeFrame(out);
  if (support.points.empty()) return out;
  if (s.type == SurfaceType::Plane) {
    Vec3d c = Vec3d::Zero();
    for (const auto& p : support.points) c += p;
    out.location = c / double(support.size());
  } else if (s.type == SurfaceType::Cylinder) {
    // Centre and radius from a circle fit of the points flattened along the axis.
    std::vector<Vec3d> flat;
    flat.reserve(support.size());
    for (const auto& p : support.points) flat.push_back(p - a * a.dot(p - s.location));
    if (auto circle = fitCircle(flat)) {
      out.location = circle->location;
      out.radius = circle->radius;
    }
  }
  return out;
}

}  // namespace

int snapAxes(std::vector<Surface>& surfaces, const std::vector<FitPoints>& supports, double allowance,
             double max_degrees) {
  const double cos_max = std::cos(max_degrees * M_PI / 180.0);
  std::vector<size_t> order(surfaces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return supports[a].size() > supports[b].size(); });
  struct Cluster {
    Vec3d sum;  // support-weighted, sign-aligned
    Vec3d direction() const { return sum.normalized(); }
  };
  std::vector<Cluster> clusters;
  std::vector<int> cluster_of(surfaces.size(), -1);
  for (size_t i : order) {
    if (!hasDirection(surfaces[i].type)) continue;
    const Vec3d d = surfaces[i].axis;
    int best = -1;
    double best_cos = cos_max;
    for (size_t c = 0; c < clusters.size(); ++c) {
      const double cs = std::abs(clusters[c].direction().dot(d));
      if (cs >= best_cos) best_cos = cs, best = int(c);
    }
    const double w = double(std::max<size_t>(supports[i].size(), 1));
    if (best < 0) {
      clusters.push_back({w * d});
      cluster_of[i] = int(clusters.size() - 1);
    } else {
      clusters[best].sum += w * (clusters[best].direction().dot(d) < 0 ? Vec3d(-d) : d);
      cluster_of[i] = best;
    }
  }
  int changed = 0;
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (cluster_of[i] < 0) continue;
    const Vec3d target = clusters[cluster_of[i]].direction();
    if (std::abs(target.dot(surfaces[i].axis)) > 1.0 - 1e-14) continue;
    const Surface snapped = withAxis(surfaces[i], target, supports[i]);
    const double before = meanSurfaceDistance(surfaces[i], supports[i].points);
    const double after = meanSurfaceDistance(snapped, supports[i].points);
    if (supports[i].points.empty() || after <= 1.5 * before + allowance + 1e-12) {
      surfaces[i] = snapped;
      ++changed;
    }
  }
  return changed;
}

void snapNearCircle(Curve& c, double relative) {
  if (c.type != CurveType::Ellipse || !(c.radius > 0)) return;
  if ((c.radius - c.minor_radius) > relative * c.radius) return;
  c.type = CurveType::Circle;
  c.radius = 0.5 * (c.radius + c.minor_radius);
  c.minor_radius = 0;
}

}  // namespace nvd::fit
