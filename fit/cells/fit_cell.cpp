#include "fit/cells/fit_cell.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <string>

#include "core/kd_tree.h"
#include "fit/primitives/fit_circle.h"
#include "fit/primitives/fit_cone.h"
#include "fit/primitives/fit_cylinder.h"
#include "fit/primitives/fit_ellipse.h"
#include "fit/primitives/fit_line.h"
#include "fit/primitives/fit_plane.h"
#include "fit/primitives/fit_sphere.h"
#include "fit/primitives/fit_torus.h"
#include "fit/cells/ransac_surfaces.h"
#include "fit/cells/trim_curve.h"

namespace nvd::fit {

namespace {

constexpr double kSimplerWithin = 1.25;   // a simpler type wins within 25 % of the best error
constexpr double kSimplerSurfaceWithin = 1.5;
constexpr size_t kMaxFitPoints = 4000;    // candidates are fitted on a subset this large
// A one-sided cell (a wedge: a curve or a vertex) holds at most a couple of input points,
// plus this share of its projected nodes.
constexpr double kOneSidedInputShare = 0.002;

FitPoints subset(const FitPoints& p, size_t max_points) {
  if (p.size() <= max_points) return p;
  FitPoints s;
  const double step = double(p.size()) / double(max_points);
  for (size_t i = 0; i < max_points; ++i) {
    const size_t k = size_t(double(i) * step);
    s.points.push_back(p.points[k]);
    if (p.hasNormals()) s.normals.push_back(p.normals[k]);
  }
  return s;
}

}  // namespace

std::optional<Curve> bestCurve(const std::vector<Vec3d>& points, double good_enough, double* error) {
  struct Candidate {
    Curve curve;
    double error;
  };
  std::vector<Candidate> candidates;  // in order of simplicity
  for (auto fit : {&fitLine, &fitCircle, &fitEllipse})
    if (auto c = fit(points)) candidates.push_back({*c, meanCurveDistance(*c, points)});
  if (candidates.empty()) return std::nullopt;
  double best = candidates[0].error;
  for (const auto& c : candidates) best = std::min(best, c.error);
  for (const auto& c : candidates)
    if (c.error <= std::max(kSimplerWithin * best + 1e-12, good_enough)) {
      *error = c.error;
      Curve curve = c.curve;
      trimCurveToPoints(curve, points);
      return curve;
    }
  return std::nullopt;
}

std::optional<Surface> fitSurfaceOfType(SurfaceType type, const FitPoints& all) {
  const FitPoints points = subset(all, kMaxFitPoints);
  switch (type) {
    case SurfaceType::Plane: return fitPlane(points);
    case SurfaceType::Cylinder: return fitCylinder(points);
    case SurfaceType::Sphere: return fitSphere(points);
    case SurfaceType::Cone: return fitCone(points);
    case SurfaceType::Torus: return fitTorus(points);
    case SurfaceType::Other: break;
  }
  return std::nullopt;
}

FitPoints preferredFitPoints(const FitPoints& points, size_t projected, bool* from_input) {
  const bool enough = points.size() >= projected + kMinInputPoints;
  if (from_input) *from_input = enough;
  if (!enough) return points;
  FitPoints input;
  input.points.assign(points.points.begin() + projected, points.points.end());
  if (points.hasNormals()) input.normals.assign(points.normals.begin() + projected, points.normals.end());
  return input;
}

const char* cellKindName(CellKind kind) {
  static const char* names[] = {"vertex", "curve", "surface", "unfit"};
  return names[int(kind)];
}

double meanSurfaceDistance(const Surface& s, const std::vector<Vec3d>& points) {
  if (points.empty()) return 0;
  double sum = 0;
  for (const auto& p : points) sum += surfaceDistance(s, p);
  return sum / double(points.size());
}

double meanCurveDistance(const Curve& c, const std::vector<Vec3d>& points) {
  if (points.empty()) return 0;
  double sum = 0;
  for (const auto& p : points) sum += curveDistance(c, p);
  return sum / double(points.size());
}

int surfaceSimplicity(SurfaceType type) {
  switch (type) {
    case SurfaceType::Plane: return 0;
    case SurfaceType::Cylinder: return 1;
    case SurfaceType::Sphere: return 2;
    case SurfaceType::Cone: return 3;
    default: return 4;
  }
}

std::optional<SurfaceFit> bestSurface(const FitPoints& all, double slack, int most_flexible) {
  const FitPoints points = subset(all, kMaxFitPoints);
  std::vector<SurfaceFit> candidates;  // in order of surfaceSimplicity
  int rank = 0;
  for (auto fit : {&fitPlane, &fitCylinder, &fitSphere, &fitCone, &fitTorus})
    if (rank++ <= most_flexible)
      if (auto s = fit(points)) candidates.push_back({*s, meanSurfaceDistance(*s, points.points)});
  if (candidates.empty()) return std::nullopt;
  double best = candidates[0].error;
  for (const auto& c : candidates) best = std::min(best, c.error);
  for (const auto& c : candidates)
    if (c.error <= kSimplerSurfaceWithin * best + slack)
      return SurfaceFit{c.surface, meanSurfaceDistance(c.surface, all.points)};
  return std::nullopt;
}

CellFit fitCell(const FitPoints& points, size_t projected, double two_sided, const FitTolerances& tol,
                uint64_t seed) {
  CellFit fit;
  projected = std::min(projected, points.size());
  if (projected < 3) return fit;
  const std::vector<Vec3d> nodes(points.points.begin(), points.points.begin() + projected);
  Vec3d centroid = Vec3d::Zero();
  for (const auto& p : nodes) centroid += p;
  centroid /= double(nodes.size());
  double spread = 0;
  for (const auto& p : nodes) spread = std::max(spread, (p - centroid).norm());
  // A wedge lies off the surface, so (almost) no input point has its nearest node there; a
  // thin convex fillet also looks one-sided (its inner nodes are too few) but holds them.
  const size_t input_points = points.size() - projected;
  const bool one_sided = two_sided < kMaxCurveTwoSided && double(input_points) <= 2.0 + kOneSidedInputShare * double(projected);
  if (one_sided && spread <= tol.vertexSpread()) {
    fit.kind = CellKind::Vertex;
    fit.vertex = centroid;
    return fit;
  }
  bool from_input = false;
  const FitPoints surface_points = preferredFitPoints(points, projected, &from_input);
  const double slack = from_input ? tol.slack() : tol.projectedSlack();
  if (one_sided) {
    double error = 0;
    if (auto curve = bestCurve(nodes, 0.5 * tol.curve(), &error); curve && error <= tol.curve()) {
      fit.kind = CellKind::Curve;
      fit.curve = *curve;
      fit.error = error;
      return fit;
    }
  }
  if (auto best = bestSurface(surface_points, slack); best && best->error <= tol.cellSurface()) {
    fit.kind = CellKind::Surface;
    std::vector<int> all(points.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
    fit.surfaces.push_back({best->surface, best->error, all});
    fit.error = best->error;
    return fit;
  }
  fit.surfaces = ransacSurfaces(points, tol, seed);
  fit.ransac = true;
  if (!fit.surfaces.empty()) {
    fit.kind = CellKind::Surface;
    double sum = 0;
    size_t n = 0;
    for (const auto& s : fit.surfaces) {
      sum += s.error * double(s.members.size());
      n += s.members.size();
    }
    fit.error = n ? sum / double(n) : 0;
  }
  return fit;
}

}  // namespace nvd::fit
