#pragma once
// What one cell is (reference notes 5.4, fixed): a vertex, a curve, one surface, or several
// surfaces (the RANSAC fallback for a cell that spans more than one primitive).
//
// Cascade. For a one-sided cell (fit/cells/two_sided_share.h: all its nodes outside the solid, as
// in the wedge around a convex edge): vertex when every
// projected node lies within vertexSpread of the centroid, curve when a line, circle or ellipse explains the projected nodes within the curve tolerance
// (about a voxel: a wedge outside a convex edge has its nodes' feet on the edge, blurred by
// the UDF of a sampled surface; a face's nodes spread over a patch): the simplest within
// 25 % of the best error. Otherwise a PCA plane when it explains the
// points, else the
// best surface (bestSurface below); when even that leaves a mean error above the surface
// tolerance, sequential RANSAC splits the cell.
#include <optional>
#include <vector>

#include "fit/primitives/curve.h"
#include "fit/primitives/fit_points.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

struct SurfaceFit {
  Surface surface;
  double error = 0;  // mean distance of its points
};

// Fits every surface type and keeps the simplest (plane < cylinder < sphere < cone < torus)
// whose mean error is at most 1.5 x the best one plus `slack`, so a plane beats a
// huge-radius cylinder and a cylinder a near-zero-angle cone even when the more flexible
// type absorbs a little more of the noise. nullopt when no fitter succeeds. Types above
// `most_flexible` (a surfaceSimplicity rank) are not tried.
std::optional<SurfaceFit> bestSurface(const FitPoints& points, double slack, int most_flexible = 4);

// bestSurface's order of preference as a rank (0 = plane ... 4 = torus): merging lets a union
// of a part's own or a simpler type lose a little on that part.
int surfaceSimplicity(SurfaceType type);

// The fitter of one type (merging refits a union with the type it already has).
std::optional<Surface> fitSurfaceOfType(SurfaceType type, const FitPoints& points);

// Line, circle or ellipse: the simplest whose mean error is within 25 % of the best one or
// below `good_enough`, trimmed to the points; nullopt when none fits. *error receives its
// mean distance. Why `good_enough`: a flat ellipse follows the wiggles of a straight joint's
// boundary points better than the line does, and by more than 25 %.
std::optional<Curve> bestCurve(const std::vector<Vec3d>& points, double good_enough, double* error);

double meanSurfaceDistance(const Surface& s, const std::vector<Vec3d>& points);
double meanCurveDistance(const Curve& c, const std::vector<Vec3d>& points);

enum class CellKind { Vertex, Curve, Surface, Unfit };
const char* cellKindName(CellKind kind);

struct CellSurface {
  Surface surface;
  double error = 0;
  std::vector<int> members;  // indices into the cell's points
};

struct CellFit {
  CellKind kind = CellKind::Unfit;
  Vec3d vertex = Vec3d::Zero();
  Curve curve;
  std::vector<CellSurface> surfaces;  // one, or several from RANSAC
  double error = 0;
  bool ransac = false;
};

// points: the cell's projected nodes first (`projected` of them), then any input points that
// fall in the cell. The vertex and curve tests look at the projected nodes only (they
// collapse onto a vertex or curve; input points near it lie on the faces around it).
// seed: for the RANSAC fallback (deterministic per cell).
// The points to fit a surface on: the input points (those after the first `projected`)
// when there are at least kMinInputPoints of them, else all. Input points are samples of
// the surface itself; projected nodes carry the UDF's error on top (about 0.15 voxel for a
// sampled surface), which would blur the choice between types.
// `from_input` (optional) tells which set it is: the type choice on projected nodes needs
// FitTolerances::projectedSlack, since every type sits on the same error floor there.
constexpr size_t kMinInputPoints = 16;
FitPoints preferredFitPoints(const FitPoints& points, size_t projected, bool* from_input = nullptr);

// two_sided: fit/cells/two_sided_share.h of the cell's nodes; only a one-sided cell (below
// kMaxCurveTwoSided) that holds (almost) no input point can be a vertex or a curve.
constexpr double kMaxCurveTwoSided = 0.2;
CellFit fitCell(const FitPoints& points, size_t projected, double two_sided, const FitTolerances& tolerances,
                uint64_t seed);

}  // namespace nvd::fit
