#include "fit/topology/curves_between.h"

#include <algorithm>

#include "core/kd_tree.h"
#include "fit/cells/fit_cell.h"
#include "fit/topology/intersect_surfaces.h"
#include "fit/cells/regularize.h"
#include "fit/topology/trim_along_boundary.h"
#include "fit/cells/trim_curve.h"

namespace nvd::fit {

namespace {

constexpr size_t kMinCurveInliers = 10;
// A candidate set's score is its boundary coverage less these: each curve beyond the first
// (one curve that explains a joint beats several that explain it as well) and a general
// intersection curve (an exact line, circle or ellipse is preferred).
constexpr double kExtraCurveCost = 0.05;
constexpr double kGeneralCurveCost = 0.1;
// Both candidate sets below this boundary coverage: the two surfaces do not really meet.
constexpr double kMinBoundaryCoverage = 0.3;
// In joint tolerances: an intersection keeps the pieces within kTrimReach of the boundary
// points, a fitted curve must fit them within kMaxFitError and lie on both surfaces within
// kOnBothSurfaces on average.
constexpr double kTrimReach = 0.6;
constexpr double kMaxFitError = 0.5;
constexpr double kOnBothSurfaces = 0.25;
constexpr size_t kMaxFitPoints = 600;

struct CandidateSet {
  std::vector<ReconstructedCurve> curves;
  double coverage = 0;
  double score = -1;
};

// Coverage of the boundary by the trimmed curves, and each curve's inliers and error.
void score(CandidateSet& set, const std::vector<Vec3d>& boundary, double joint, double step) {
  if (set.curves.empty()) return;
  std::vector<Vec3f> samples;
  std::vector<int> owner;
  for (size_t c = 0; c < set.curves.size(); ++c) {
    const Curve& curve = set.curves[c].curve;
    const double length = curveLength(curve);
    const int n = std::max(2, int(length / step) + 1);
    for (int i = 0; i < n; ++i) {
      samples.push_back(curvePoint(curve, curve.first + (curve.last - curve.first) * i / (n - 1)).cast<float>());
      owner.push_back(int(c));
    }
  }
  const KdTree tree(samples);
  std::vector<double> sum(set.curves.size(), 0.0);
  size_t covered = 0;
  for (const auto& p : boundary) {
    const auto [d2, i] = tree.nearest(p.cast<float>());
    if (i < 0 || d2 > joint * joint) continue;
    ++covered;
    ReconstructedCurve& rc = set.curves[owner[i]];
    ++rc.inliers;
    sum[owner[i]] += curveDistance(rc.curve, p);
  }
  bool general = false;
  for (size_t c = 0; c < set.curves.size(); ++c) {
    set.curves[c].error = set.curves[c].inliers ? sum[c] / double(set.curves[c].inliers) : 0;
    general = general || set.curves[c].curve.type == CurveType::Other;
  }
  // Pieces that explain almost nothing are slivers of a near-tangent intersection.
  set.curves.erase(std::remove_if(set.curves.begin(), set.curves.end(),
                                  [](const ReconstructedCurve& c) { return c.inliers < kMinCurveInliers; }),
                   set.curves.end());
  set.coverage = double(covered) / double(std::max<size_t>(boundary.size(), 1));
  set.score = set.curves.empty() ? -1 : set.coverage - kExtraCurveCost * double(set.curves.size() - 1) - (general ? kGeneralCurveCost : 0.0);
}

}  // namespace

std::vector<ReconstructedCurve> curvesBetween(const Surface& a, const Surface& b, const std::vector<Vec3d>& boundary,
                                              const FitTolerances& tol) {
  if (boundary.size() < 3) return {};
  const double joint = tol.joint(), step = 0.5 * tol.voxel;
  std::vector<Vec3f> bf;
  bf.reserve(boundary.size());
  for (const auto& p : boundary) bf.push_back(p.cast<float>());
  const KdTree tree(bf);

  CandidateSet exact;
  for (Curve candidate : intersectSurfaces(a, b, step)) {
    snapNearCircle(candidate);
    for (Curve& piece : trimAlongBoundary(candidate, tree, kTrimReach * joint, step, 2.0 * tol.voxel, 2.0 * joint)) {
      ReconstructedCurve rc;
      rc.curve = std::move(piece);
      rc.source = CurveSource::Intersection;
      exact.curves.push_back(std::move(rc));
    }
  }
  score(exact, boundary, joint, step);

  CandidateSet fitted;
  double error = 0;
  // A curve fitted to the boundary must lie on both surfaces (a joint), not between them.
  auto onBoth = [&](const Curve& c) {
    double da = 0, db = 0;
    const int n = 32;
    for (int i = 0; i < n; ++i) {
      const Vec3d p = curvePoint(c, c.first + (c.last - c.first) * (i + 0.5) / n);
      da += surfaceDistance(a, p);
      db += surfaceDistance(b, p);
    }
    return da / n <= kOnBothSurfaces * joint && db / n <= kOnBothSurfaces * joint;
  };
  // The fit needs a few hundred points, not the thousands a long joint has (the ellipse's
  // refinement costs per point); the trim below still sees them all.
  std::vector<Vec3d> fit_points;
  const size_t stride = std::max<size_t>(1, boundary.size() / kMaxFitPoints);
  for (size_t i = 0; i < boundary.size(); i += stride) fit_points.push_back(boundary[i]);
  auto c = bestCurve(fit_points, kOnBothSurfaces * joint, &error);
  // Two planes meet in their intersection line: a fitted ellipse or circle between them follows
  // a noisy boundary, not the joint (a noisy cube's edges came out as flat ellipses).
  const bool planes = a.type == SurfaceType::Plane && b.type == SurfaceType::Plane;
  if (c && planes && c->type != CurveType::Line) c.reset();
  if (c) trimCurveToPoints(*c, boundary);
  if (c && error <= kMaxFitError * joint && onBoth(*c)) {
    snapNearCircle(*c);
    ReconstructedCurve rc;
    rc.curve = *c;
    rc.source = CurveSource::CommonBoundary;
    fitted.curves.push_back(std::move(rc));
    score(fitted, boundary, joint, step);
  }

  CandidateSet& best = fitted.score > exact.score ? fitted : exact;
  if (best.curves.empty() || best.coverage < kMinBoundaryCoverage) return {};
  return best.curves;
}

}  // namespace nvd::fit
