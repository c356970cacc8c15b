#include "fit/complete_model.h"

#include <TopExp_Explorer.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/number_text.h"
#include "fit/topology/find_vertices.h"
#include "fit/brep/model_solid.h"
#include "fit/brep/points_on_faces.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/cells/ransac_surfaces.h"
#include "fit/reconstruct_stages.h"
#include "fit/cells/regularize.h"

namespace nvd::fit {

namespace {

// The model surface that leads a snap is sampled at about this many of its nodes.
constexpr size_t kMaxLeadingPoints = 2000;
// A found surface that the snap left farther than this (degrees) from the model's direction
// did not take it (its error rose): it is dropped.
constexpr double kMaxSnapMissDegrees = 0.5;

using Clock = std::chrono::steady_clock;

// A surface found in a cluster, with the input points it was fitted on.
struct FoundSurface {
  Surface surface;
  std::vector<Vec3d> points;
};

bool hasFaces(const TopoDS_Shape& shape) {
  return !shape.IsNull() && TopExp_Explorer(shape, TopAbs_FACE).More();
}

size_t pointCount(const std::vector<PointCluster>& clusters) {
  size_t n = 0;
  for (const auto& c : clusters) n += c.points.size();
  return n;
}

// The clusters of input points that no face of the solid comes near: the solid's own measure
// (buildModelSolid measures at the same bar) where it took one, else measured here (the shells
// of an invalid solid).
std::vector<PointCluster> clustersOffFaces(const SolidResult& solid, const PointCloud& points,
                                           const FitTolerances& tol, double link, const CompletionOptions& o) {
  if (!hasFaces(solid.shape) || points.points.empty()) return {};
  std::vector<char> off = solid.on_faces.size() == points.size()
                              ? solid.on_faces
                              : pointsOnFaces(solid.shape, points.points, tol.unexplained());
  for (char& c : off) c = !c;
  return clusterPoints(points.points, off, link, o.min_cluster_points);
}

// A found surface with an axis (a plane's normal) must share a direction with the model, onto
// which it is snapped: mechanical parts are built from aligned features, while a strip of a
// fillet or chamfer that a tilted cylinder fits (three on the flange of docs/guide.md with its
// true normals, surface F1 0.67 -> 0.62) shares none. nullopt: no such direction, or the snap
// raises its error (fit/cells/regularize.h).
std::optional<Surface> alignedWithModel(const FoundSurface& f, const Reconstruction& model, const UdfGrid& udf,
                                        const FitTolerances& tol, const CompletionOptions& o) {
  if (f.surface.type == SurfaceType::Sphere) return f.surface;
  const ReconstructedSurface* nearest = nullptr;
  double best = std::cos(o.max_misalignment_degrees * M_PI / 180.0);
  for (const auto& s : model.surfaces)
    if (s.surface.type != SurfaceType::Sphere && std::abs(s.surface.axis.dot(f.surface.axis)) >= best)
      best = std::abs(s.surface.axis.dot(f.surface.axis)), nearest = &s;
  if (!nearest) return std::nullopt;
  // The model surface leads the snap: its support (its nodes' feet on it) outweighs the points.
  FitPoints model_support, found_support;
  model_support.points = supportFeet(*nearest, udf, kMaxLeadingPoints);
  if (model_support.size() <= f.points.size()) return f.surface;  // already within the bound; nothing leads
  found_support.points = f.points;
  std::vector<Surface> pair{nearest->surface, f.surface};
  snapAxes(pair, {model_support, found_support}, kSnapAllowanceVoxels * tol.voxel, o.max_misalignment_degrees);
  if (std::abs(pair[1].axis.dot(nearest->surface.axis)) < std::cos(kMaxSnapMissDegrees * M_PI / 180.0)) return std::nullopt;
  return pair[1];
}

size_t nearestNode(const UdfGrid& udf, const Vec3d& p) {
  const int R = udf.resolution;
  int c[3];
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::lround((p[a] + 1.0) * 0.5 * (R - 1))), 0, R - 1);
  return udf.node(c[0], c[1], c[2]);
}

// Sequential RANSAC over each cluster's points at their own spacing. Points a model surface
// supported nearby explains (a pocket floor the solid left out for want of its walls) are left
// out, so what remains is the surfaces the model lacks, and a found surface the model has is
// not added again.
std::vector<FoundSurface> surfacesInClusters(const std::vector<PointCluster>& clusters, const PointCloud& points,
                                             const Reconstruction& model, const UdfGrid& udf, const FitTolerances& tol,
                                             double spacing, uint64_t seed, const CompletionOptions& o) {
  std::vector<FoundSurface> found;
  RansacOptions ro;
  ro.min_inliers = o.min_inliers;
  ro.spacing = spacing;
  ro.simpler_share = kSimplerShare;
  const std::vector<int32_t> owner = ownerGrid(model, udf.nodeCount());
  const auto surface_of = [&](int32_t s) -> const Surface& { return model.surfaces[s].surface; };
  const double bar = tol.unexplained();
  for (size_t c = 0; c < clusters.size() && int(found.size()) < o.max_new_surfaces; ++c) {
    FitPoints fp;
    for (int i : clusters[c].points) {
      const Vec3d p = points.points[i].cast<double>();
      const Vec3d n = points.hasNormals() ? Vec3d(points.normals[i].cast<double>()) : Vec3d::Zero();
      if (explainedByOwnerNear(owner, udf.resolution, nearestNode(udf, p), p, bar, surface_of, nullptr,
                               points.hasNormals() ? &n : nullptr, o.min_normal_cos))
        continue;
      fp.points.push_back(p);
      if (points.hasNormals()) fp.normals.push_back(points.normals[i].cast<double>());
    }
    for (const CellSurface& cs : ransacSurfaces(fp, tol, seed + 7919 * c, ro)) {
      FoundSurface f{cs.surface, {}};
      for (int m : cs.members) f.points.push_back(fp.points[m]);
      const auto explains = [&](const Surface& s) { return meanSurfaceDistance(s, f.points) <= tol.surface(); };
      const bool known = std::any_of(model.surfaces.begin(), model.surfaces.end(),
                                     [&](const ReconstructedSurface& s) { return explains(s.surface); }) ||
                         std::any_of(found.begin(), found.end(), [&](const FoundSurface& g) { return explains(g.surface); });
      if (known || int(found.size()) >= o.max_new_surfaces) continue;
      if (auto aligned = alignedWithModel(f, model, udf, tol, o)) {
        f.surface = *aligned;
        found.push_back(std::move(f));
      }
    }
  }
  return found;
}

// The model's owner grid with the found surfaces' claims: a band node within `reach` of a found
// surface's points goes to it when it lies closer to it than to its owner (found surfaces
// numbered after the model's).
std::vector<int32_t> ownersWithFound(const Reconstruction& model, const std::vector<FoundSurface>& found,
                                     const UdfGrid& udf, float band, double reach, const FitTolerances& tol) {
  std::vector<int32_t> owner = ownerGrid(model, udf.nodeCount());
  const int R = udf.resolution;
  const int span = int(std::ceil(reach / tol.voxel));
  const auto surfaceOf = [&](int32_t s) -> const Surface& {
    return s < int32_t(model.surfaces.size()) ? model.surfaces[s].surface : found[s - model.surfaces.size()].surface;
  };
  for (size_t f = 0; f < found.size(); ++f) {
    const int32_t id = int32_t(model.surfaces.size() + f);
    for (const Vec3d& p : found[f].points) {
      const size_t centre = nearestNode(udf, p);
      const int c[3] = {int(centre / (size_t(R) * R)), int((centre / R) % R), int(centre % R)};
      for (int i = std::max(0, c[0] - span); i <= std::min(R - 1, c[0] + span); ++i)
        for (int j = std::max(0, c[1] - span); j <= std::min(R - 1, c[1] + span); ++j)
          for (int k = std::max(0, c[2] - span); k <= std::min(R - 1, c[2] + span); ++k) {
            const size_t v = udf.node(i, j, k);
            const Vec3d q = udf.position(i, j, k);
            if (udf.data[4 * v] > band || (q - p).norm() > reach || owner[v] == id) continue;
            const double d = surfaceDistance(found[f].surface, q);
            if (d > tol.inlier() || (owner[v] >= 0 && surfaceDistance(surfaceOf(owner[v]), q) <= d)) continue;
            owner[v] = id;
          }
    }
  }
  return owner;
}

// The model with the found surfaces added: nodes from `owner`, curves and vertices read off
// the new owners as fit::reconstruct reads them.
Reconstruction withFoundSurfaces(const Reconstruction& model, const std::vector<FoundSurface>& found,
                                 const std::vector<int32_t>& owner, const UdfGrid& udf, const FitTolerances& tol) {
  Reconstruction next = model;
  for (const FoundSurface& f : found) {
    ReconstructedSurface rs;
    rs.surface = f.surface;
    rs.error = meanSurfaceDistance(f.surface, f.points);
    rs.from_completion = true;
    next.surfaces.push_back(std::move(rs));
  }
  for (auto& s : next.surfaces) s.nodes.clear();
  for (size_t v = 0; v < owner.size(); ++v)
    if (owner[v] >= 0) next.surfaces[owner[v]].nodes.push_back(v);
  next.curves.clear();
  next.ff.clear();
  curvesAlongBoundaries(udf, owner, boundaryStep(tol), tol, next);
  CurveNetwork network = findVertices(std::move(next.curves), 2.0 * tol.joint());
  next.curves = std::move(network.curves);
  next.vertices = std::move(network.vertices);
  return next;
}

// The status of a solid with `clusters` left: never "ok" while a cluster remains.
std::string statusWith(const std::string& status, const std::vector<PointCluster>& clusters,
                       const CompletionReport& c, const CanonicalFrame& frame) {
  std::string text = status;
  if (!clusters.empty()) {
    const std::string missing = "features missing: " + unexplainedSummary(clusters, frame);
    text = text.rfind("ok", 0) == 0 ? missing + text.substr(2) : text + "; " + missing;
  }
  if (c.added_surfaces > 0)
    text += "; completion added " + std::to_string(c.added_surfaces) + " surfaces in " + std::to_string(c.rounds) +
            (c.rounds == 1 ? " round" : " rounds");
  return text;
}

}  // namespace

std::string unexplainedSummary(const std::vector<PointCluster>& clusters, const CanonicalFrame& frame) {
  if (clusters.empty()) return "";
  const Vec3d at = frame.toUser(clusters[0].centre);
  const std::string where = "(" + numberText(at.x()) + ", " + numberText(at.y()) + ", " + numberText(at.z()) + ")";
  if (clusters.size() == 1)
    return "1 cluster of " + std::to_string(clusters[0].points.size()) + " input points lies off the faces, at " + where;
  return std::to_string(clusters.size()) + " clusters of input points lie off the faces (" +
         std::to_string(pointCount(clusters)) + " points; the largest, " + std::to_string(clusters[0].points.size()) +
         ", at " + where + ")";
}

Completion completeModel(Reconstruction model, SolidResult solid, const UdfGrid& udf, const PointCloud& points,
                         const ReconstructOptions& fit, const CanonicalFrame& frame, const CompletionOptions& o) {
  const auto t0 = Clock::now();
  FitTolerances tol;
  tol.voxel = gridSpacing(udf.resolution);
  tol.noise = model.noise;
  tol.denoised = fit.denoised;
  const double spacing = std::max(tol.voxel, medianPointSpacing(points.points));
  const double link = std::max(o.min_link_voxels * tol.voxel, o.link_spacings * spacing);
  CompletionReport c;
  c.ran = true;
  c.unexplained = clustersOffFaces(solid, points, tol, link, o);
  for (int round = 0; o.complete && round < o.max_rounds && !c.unexplained.empty(); ++round) {
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.max_seconds) break;
    const auto found = surfacesInClusters(c.unexplained, points, model, udf, tol, spacing, fit.seed + round, o);
    if (found.empty()) break;
    ++c.tried_rounds;
    const auto owner = ownersWithFound(model, found, udf, fit.band, std::max(spacing, tol.inlier()), tol);
    Reconstruction next = withFoundSurfaces(model, found, owner, udf, tol);
    SolidResult next_solid = buildModelSolid(next, udf, points);
    auto next_clusters = clustersOffFaces(next_solid, points, tol, link, o);
    // Kept only when the solid stays as valid and explains more of the points.
    const bool better = (next_solid.valid || !solid.valid) && pointCount(next_clusters) < pointCount(c.unexplained) &&
                        next_solid.points_on_faces >= solid.points_on_faces;
    if (!better) break;
    c.added_surfaces += int(found.size());
    ++c.rounds;
    model = std::move(next);
    solid = std::move(next_solid);
    c.unexplained = std::move(next_clusters);
  }
  c.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  solid.status = statusWith(solid.status, c.unexplained, c, frame);
  return {std::move(model), std::move(solid), std::move(c)};
}

}  // namespace nvd::fit
