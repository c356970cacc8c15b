#include "fit/reconstruct.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <optional>

#include "core/error.h"
#include "fit/cells/common_boundaries.h"
#include "fit/topology/curves_between.h"
#include "fit/topology/find_vertices.h"
#include "fit/cells/projected_points.h"
#include "fit/cells/ransac_surfaces.h"
#include "fit/reconstruct_stages.h"
#include "fit/cells/regularize.h"
#include "normals/estimate_noise.h"

namespace nvd::fit {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The residue's points: band nodes that no surface took and that no surface owning a node
// close by comes near (within the joint tolerance), and input points the surfaces around them
// do not come close to. `nodes` receives each point's node.
FitPoints residuePoints(const std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                        const SupportPoints& support, const FitTolerances& tol, float band, std::vector<size_t>& nodes,
                        Reconstruction& r) {
  const UdfGrid& udf = support.udf();
  const int R = udf.resolution;
  // Nodes just off a fitted surface are its UDF's blur near edges, not a missing face; but an
  // infinite surface passing by far from where it is supported explains nothing.
  std::vector<size_t> unowned;
  for (size_t v = 0; v < udf.nodeCount(); ++v)
    if (owner[v] < 0 && udf.data[4 * v] <= band) unowned.push_back(v);
  const auto surface_of = [&](int32_t s) -> const Surface& { return instances[s].surface; };
  const auto explainedNear = [&](size_t v, const Vec3d& q, double bar, int* owners = nullptr) {
    return explainedByOwnerNear(owner, R, v, q, bar, surface_of, owners);
  };
  std::vector<char> unexplained(unowned.size(), 0);
  tbb::parallel_for(size_t(0), unowned.size(), [&](size_t n) {
    unexplained[n] = !explainedNear(unowned[n], projectedPoint(udf, unowned[n]), tol.joint());
  });
  std::vector<size_t> residue;
  for (size_t i = 0; i < unowned.size(); ++i)
    if (unexplained[i]) residue.push_back(unowned[i]);
  FitPoints fp = projectedPoints(udf, residue, support.thin(), &nodes);
  // A face only a few voxels wide between two others (a low step, a narrow band) has no cell of
  // its own, and its band nodes are owned by or blurred into its neighbours; but its input
  // points are exact samples that sit voxels away from both. The bar is twice the inlier
  // distance: the fitted surfaces miss clean samples by a fraction of a voxel, and noise by its
  // spread. Points with no surface around at all are left out: their nodes are in the residue
  // already, and where the cells failed wholesale (half an occt-misc part's points) they flood
  // the RANSAC with pieces of many faces.
  const auto& node_points = support.nodePoints();
  const PointCloud& points = support.points();
  const double point_bar = tol.unexplained();
  std::vector<char> point_unexplained(node_points.size(), 0);
  tbb::parallel_for(size_t(0), node_points.size(), [&](size_t n) {
    const Vec3d q = points.points[node_points[n].second].cast<double>();
    int owners = 0;
    point_unexplained[n] = !explainedNear(node_points[n].first, q, point_bar, &owners) && owners > 0;
  });
  for (size_t n = 0; n < node_points.size(); ++n) {
    if (!point_unexplained[n]) continue;
    const size_t v = node_points[n].first;
    fp.points.push_back(points.points[node_points[n].second].cast<double>());
    fp.normals.push_back(support.normalOf(node_points[n].second, v));
    nodes.push_back(v);
    ++r.residue_points;
  }
  return fp;
}

}  // namespace

void addResidueSurfaces(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                        const SupportPoints& support, const FitTolerances& tol, float band, uint64_t seed,
                        Reconstruction& r) {
  std::vector<size_t> residue_kept;
  const FitPoints fp = residuePoints(instances, owner, support, tol, band, residue_kept, r);
  RansacOptions ro;
  // About a 5 x 5 voxel patch (projected nodes are about one per voxel of surface).
  ro.min_inliers = 25;
  ro.max_surfaces = 32;
  // The residue is scattered over what the cells missed, often bits of several faces side
  // by side, and a torus bends through several of them (at R = 72 one covered a flange's
  // rim: its cylinder, fillet and chamfer). A missing fillet ring is rare by comparison.
  ro.most_flexible = SurfaceType::Cone;
  ro.simpler_share = kSimplerShare;
  const auto found = ransacSurfaces(fp, tol, seed ^ 0x9e3779b97f4a7c15ULL, ro);
  for (const auto& cs : found) {
    std::vector<size_t> nodes;
    std::vector<Vec3d> pts;
    for (int m : cs.members) {
      nodes.push_back(residue_kept[m]);
      pts.push_back(fp.points[m]);
    }
    // A piece of a surface we already have joins it instead of becoming a duplicate.
    int same = -1;
    for (size_t s = 0; s < instances.size() && same < 0; ++s)
      if (instances[s].alive && instances[s].surface.type == cs.surface.type &&
          meanSurfaceDistance(instances[s].surface, pts) <= tol.surface())
        same = int(s);
    if (same >= 0) {
      instances[same].seeds.insert(instances[same].seeds.end(), nodes.begin(), nodes.end());
    } else {
      instances.push_back({cs.surface, nodes, {}, true, true});
      ++r.residue_surfaces;
    }
  }
}

// A cell a few voxels tall holds too few input points for its fit, so its type was chosen
// on projected nodes, whose UDF bends towards the faces beside it near an edge; a torus or
// sphere follows that bend better than the cylinder the face is (the corner rounds of a
// plate, a short hole). Grown over the whole face, the support holds enough exact samples
// to choose again by bestSurface's rule among the types up to the one it has.
int simplerTypes(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                 const SupportPoints& support, const FitTolerances& tol) {
  std::vector<std::vector<size_t>> owned = nodesOfEachSurface(owner, instances.size());
  std::vector<std::optional<Surface>> simpler(instances.size());
  tbb::parallel_for(size_t(0), instances.size(), [&](size_t s) {
    const SurfaceInstance& inst = instances[s];
    const int rank = surfaceSimplicity(inst.surface.type);
    if (!inst.alive || rank < surfaceSimplicity(SurfaceType::Sphere)) return;
    bool from_input = false;
    const FitPoints fp = support.preferred(owned[s], &from_input);
    if (!from_input) return;
    const auto best = bestSurface(fp, tol.slack(), rank);
    if (best && surfaceSimplicity(best->surface.type) < rank && best->error <= tol.surface())
      simpler[s] = best->surface;
  });
  int changed = 0;
  for (size_t s = 0; s < instances.size(); ++s)
    if (simpler[s]) {
      instances[s].surface = *simpler[s];
      instances[s].seeds = std::move(owned[s]);  // what it was chosen on, for the merge after
      ++changed;
    }
  return changed;
}

void finalSurfaces(const std::vector<SurfaceInstance>& instances, std::vector<int32_t>& owner,
                   const SupportPoints& support, const FitTolerances& tol, Reconstruction& r) {
  std::vector<int> index(instances.size(), -1);
  for (size_t s = 0; s < instances.size(); ++s) {
    if (!instances[s].alive) continue;
    index[s] = int(r.surfaces.size());
    ReconstructedSurface rs;
    rs.surface = instances[s].surface;
    rs.cells = instances[s].cells;
    rs.from_residue = instances[s].residue;
    r.surfaces.push_back(std::move(rs));
  }
  for (size_t v = 0; v < owner.size(); ++v)
    if (owner[v] >= 0) {
      owner[v] = index[owner[v]];
      r.surfaces[owner[v]].nodes.push_back(v);
    }
  std::vector<FitPoints> supports;
  std::vector<Surface> surfaces;
  for (const auto& s : r.surfaces) {
    supports.push_back(support.preferred(s.nodes));
    surfaces.push_back(s.surface);
  }
  // A twentieth of a voxel: a fraction of a degree on a face, far below what a real tilt costs.
  r.snapped_axes = snapAxes(surfaces, supports, kSnapAllowanceVoxels * tol.voxel);
  for (size_t s = 0; s < r.surfaces.size(); ++s) {
    r.surfaces[s].surface = surfaces[s];
    r.surfaces[s].error = meanSurfaceDistance(surfaces[s], supports[s].points);
  }
}

void curvesAlongBoundaries(const UdfGrid& udf, const std::vector<int32_t>& owner, double max_step,
                           const FitTolerances& tol, Reconstruction& r) {
  const auto boundaries = commonBoundaries(udf, owner, max_step);
  // Each pair's curves on their own (in parallel), kept in the pairs' order.
  std::vector<std::vector<ReconstructedCurve>> pair_curves(boundaries.size());
  tbb::parallel_for(size_t(0), boundaries.size(), [&](size_t i) {
    const CommonBoundary& b = boundaries[i];
    if (b.contacts >= kMinContacts)
      pair_curves[i] = curvesBetween(r.surfaces[b.a].surface, r.surfaces[b.b].surface, b.points, tol);
  });
  for (size_t i = 0; i < boundaries.size(); ++i) {
    const CommonBoundary& b = boundaries[i];
    std::vector<ReconstructedCurve>& curves = pair_curves[i];
    if (curves.empty()) continue;
    r.ff.push_back({b.a, b.b});
    for (auto& c : curves) {
      c.surfaces = {b.a, b.b};
      r.curves.push_back(std::move(c));
    }
  }
}

std::vector<std::vector<size_t>> nodesOfEachSurface(const std::vector<int32_t>& owner, size_t count) {
  std::vector<std::vector<size_t>> nodes(count);
  for (size_t v = 0; v < owner.size(); ++v)
    if (owner[v] >= 0) nodes[owner[v]].push_back(v);
  return nodes;
}

bool explainedByOwnerNear(const std::vector<int32_t>& owner, int R, size_t v, const Vec3d& q, double bar,
                          const std::function<const Surface&(int32_t)>& surface_of, int* owners,
                          const Vec3d* normal, double min_cos) {
  const int i = int(v / (size_t(R) * R)), j = int((v / R) % R), k = int(v % R);
  int32_t checked[kMaxNearbyOwners];
  int count = 0;
  for (int dx = -kExplainReach; dx <= kExplainReach; ++dx)
    for (int dy = -kExplainReach; dy <= kExplainReach; ++dy)
      for (int dz = -kExplainReach; dz <= kExplainReach; ++dz) {
        const int x = i + dx, y = j + dy, z = k + dz;
        if (x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
        const int32_t s = owner[(size_t(x) * R + y) * R + z];
        if (s < 0 || std::find(checked, checked + count, s) != checked + count) continue;
        if (surfaceDistance(surface_of(s), q) <= bar &&
            (!normal || std::abs(normal->dot(surfaceNormal(surface_of(s), q))) >= min_cos))
          return true;
        if (count < kMaxNearbyOwners) checked[count++] = s;
      }
  if (owners) *owners = count;
  return false;
}

ReconstructOptions forDenoisedPoints(ReconstructOptions options, const normals::DenoiseReport& denoise) {
  if (options.noise < 0 && denoise.applied) options.noise = denoise.noise_before;
  options.denoised = denoise.applied;
  return options;
}

Reconstruction reconstruct(const UdfGrid& udf, const LabelGrid& labels, const PointCloud& points,
                           const ReconstructOptions& o) {
  if (udf.channels != 4 || labels.resolution != udf.resolution)
    throw Error("reconstruct: the UDF grid (4 channels) and the cell labels must have the same resolution");
  Reconstruction r;
  FitTolerances tol;
  tol.voxel = gridSpacing(udf.resolution);
  tol.noise = o.noise >= 0 ? o.noise : normals::estimateNoise(points);
  tol.denoised = o.denoised;
  r.noise = tol.noise;

  auto t0 = Clock::now();
  const SupportPoints support(udf, points, o.use_input_points, 0.25 * tol.voxel);
  std::vector<SurfaceInstance> instances = cellInstances(labels, support, tol, o.seed, r);
  r.times.push_back({"fit cells", since(t0)});

  t0 = Clock::now();
  SurfaceGrowth growth(support, tol, o.band, o.merge_rounds, instances);
  std::vector<int32_t> owner = growth.mergeAdjacent(instances, r);
  r.times.push_back({"grow and merge", since(t0)});

  t0 = Clock::now();
  if (o.residue_ransac) {
    addResidueSurfaces(instances, owner, support, tol, o.band, o.seed, r);
    growth.claimSeeds(instances);
    owner = r.residue_surfaces > 0 ? growth.mergeAdjacent(instances, r) : growth.grown(instances);
  }
  r.times.push_back({"residue ransac", since(t0)});

  t0 = Clock::now();
  r.simpler_types = simplerTypes(instances, owner, support, tol);
  // The pieces of one face that were given flexible types apart (a chamfer cone split into
  // three tori) are now the same surface, and two coincident faces break the arrangement.
  if (r.simpler_types > 0) owner = growth.mergeAdjacent(instances, r);
  if (const int disjoint = growth.mergeDisjoint(instances); disjoint > 0) {
    r.merged_surfaces += disjoint;
    owner = growth.grown(instances);
  }
  if (const int absorbed = absorbFragments(instances, owner, support, tol); absorbed > 0) {
    r.absorbed_fragments = absorbed;
    owner = growth.grown(instances);
  }
  finalSurfaces(instances, owner, support, tol, r);
  r.times.push_back({"retype and merge", since(t0)});

  t0 = Clock::now();
  curvesAlongBoundaries(udf, owner, growth.options().max_step, tol, r);
  r.times.push_back({"curves", since(t0)});

  t0 = Clock::now();
  CurveNetwork network = findVertices(std::move(r.curves), 2.0 * tol.joint());
  r.curves = std::move(network.curves);
  r.vertices = std::move(network.vertices);
  r.times.push_back({"vertices", since(t0)});
  return r;
}

}  // namespace nvd::fit
