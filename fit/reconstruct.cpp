#include "fit/reconstruct.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/kd_tree.h"
#include "fit/common_boundaries.h"
#include "fit/curves_between.h"
#include "fit/find_vertices.h"
#include "fit/fit_cell.h"
#include "fit/fit_tolerances.h"
#include "fit/grow_surfaces.h"
#include "fit/projected_points.h"
#include "fit/ransac_surfaces.h"
#include "fit/regularize.h"
#include "fit/two_sided_share.h"
#include "normals/estimate_noise.h"

namespace nvd::fit {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Instance {
  Surface surface;
  std::vector<size_t> seeds;  // nodes it was fitted on (cells, RANSAC members)
  std::vector<int> cells;
  bool residue = false;
  bool alive = true;
};

// Seeds of every live instance written into a fresh owner grid.
std::vector<int32_t> seedOwners(size_t nodes, const std::vector<Instance>& instances) {
  std::vector<int32_t> owner(nodes, -1);
  for (size_t s = 0; s < instances.size(); ++s)
    if (instances[s].alive)
      for (size_t v : instances[s].seeds) owner[v] = int32_t(s);
  return owner;
}

std::vector<Surface> surfacesOf(const std::vector<Instance>& instances) {
  std::vector<Surface> s;
  for (const auto& i : instances) s.push_back(i.surface);
  return s;
}

}  // namespace

const char* curveSourceName(CurveSource source) {
  static const char* names[] = {"intersection", "common_boundary", "cell"};
  return names[int(source)];
}

Reconstruction reconstruct(const UdfGrid& udf, const LabelGrid& labels, const PointCloud& points,
                           const ReconstructOptions& o) {
  if (udf.channels != 4 || labels.resolution != udf.resolution)
    throw Error("reconstruct: the UDF grid (4 channels) and the cell labels must have the same resolution");
  Reconstruction r;
  const int R = udf.resolution;
  const size_t N = udf.nodeCount();
  FitTolerances tol;
  tol.voxel = gridSpacing(R);
  tol.noise = o.noise >= 0 ? o.noise : normals::estimateNoise(points);
  r.noise = tol.noise;
  const double thin = 0.25 * tol.voxel;
  const size_t min_cell_points = 10;

  // 1. One fit per cell.
  auto t0 = Clock::now();
  int cells = 0;
  for (int32_t l : labels.data) cells = std::max(cells, l + 1);
  std::vector<std::vector<size_t>> cell_nodes(cells);
  for (size_t v = 0; v < N; ++v)
    if (labels.data[v] >= 0) cell_nodes[labels.data[v]].push_back(v);
  // Input points by their nearest grid node, so every node set also brings the input
  // points that fall on it (exact samples where the projected nodes carry the UDF's error).
  std::vector<std::pair<size_t, int>> node_points;
  if (o.use_input_points)
    for (size_t i = 0; i < points.size(); ++i) {
      int idx[3];
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        idx[a] = int(std::lround((double(points.points[i][a]) + 1.0) * 0.5 * (R - 1)));
        inside = inside && idx[a] >= 0 && idx[a] < R;
      }
      if (inside) node_points.push_back({(size_t(idx[0]) * R + idx[1]) * R + idx[2], int(i)});
    }
  std::sort(node_points.begin(), node_points.end());
  // Projected points of `nodes` (thinned) plus their input points.
  auto supportPoints = [&](const std::vector<size_t>& nodes, size_t* projected = nullptr) {
    FitPoints fp = projectedPoints(udf, nodes, thin);
    if (projected) *projected = fp.size();
    if (node_points.empty()) return fp;
    for (size_t v : nodes) {
      auto it = std::lower_bound(node_points.begin(), node_points.end(), std::pair<size_t, int>{v, -1});
      for (; it != node_points.end() && it->first == v; ++it) {
        fp.points.push_back(points.points[it->second].cast<double>());
        fp.normals.push_back(points.hasNormals() ? Vec3d(points.normals[it->second].cast<double>())
                                                 : projectedNormal(udf, v));
      }
    }
    return fp;
  };
  // The points to fit the surface of `nodes` on. Two statements on purpose: as arguments of
  // one call, the count could be read before supportPoints has set it.
  auto preferredSupport = [&](const std::vector<size_t>& nodes, bool* from_input = nullptr) {
    size_t projected = 0;
    const FitPoints support = supportPoints(nodes, &projected);
    return preferredFitPoints(support, projected, from_input);
  };
  std::vector<CellFit> fits(cells);
  tbb::parallel_for(0, cells, [&](int c) {
    size_t projected = 0;
    const FitPoints fp = supportPoints(cell_nodes[c], &projected);
    if (projected >= min_cell_points)
      fits[c] = fitCell(fp, projected, twoSidedShare(udf, cell_nodes[c]), tol, o.seed * 1000003ULL + uint64_t(c));
  });
  r.cells = cells;
  std::vector<Instance> instances;
  for (int c = 0; c < cells; ++c) {
    const CellFit& f = fits[c];
    switch (f.kind) {
      case CellKind::Vertex: ++r.vertex_cells; break;
      case CellKind::Curve: ++r.curve_cells; break;
      case CellKind::Unfit: ++r.unfit_cells; break;
      case CellKind::Surface: ++r.surface_cells; break;
    }
    if (f.kind != CellKind::Surface) continue;
    if (f.ransac) ++r.ransac_cells;
    if (f.surfaces.size() == 1) {
      instances.push_back({f.surfaces[0].surface, cell_nodes[c], {c}, false, true});
      continue;
    }
    // Several surfaces in one cell: every node of the cell goes to the closest of them
    // within the inlier tolerance; the rest stay free for growth.
    const size_t first = instances.size();
    for (const auto& cs : f.surfaces) instances.push_back({cs.surface, {}, {c}, false, true});
    for (size_t v : cell_nodes[c]) {
      const Vec3d q = projectedPoint(udf, v);
      double best = tol.inlier();
      int which = -1;
      for (size_t k = 0; k < f.surfaces.size(); ++k) {
        const double d = surfaceDistance(f.surfaces[k].surface, q);
        if (d < best) best = d, which = int(k);
      }
      if (which >= 0) instances[first + which].seeds.push_back(v);
    }
  }
  r.times.push_back({"fit cells", since(t0)});

  // 2. Grow and merge.
  t0 = Clock::now();
  std::vector<uint8_t> claimable(N, 0);
  {
    const std::vector<int32_t> seeds = seedOwners(N, instances);
    for (size_t v = 0; v < N; ++v) claimable[v] = seeds[v] < 0 && udf.data[4 * v] <= o.band;
  }
  GrowthOptions growth;
  growth.accept = tol.inlier();
  growth.max_step = 3.0 * tol.voxel;
  const int64_t min_contacts = 3;
  auto grown = [&]() {
    std::vector<int32_t> owner = seedOwners(N, instances);
    growSurfaces(udf, surfacesOf(instances), owner, claimable, growth);
    return owner;
  };
  // Adjacent surfaces whose union one surface explains become that surface. Run after the
  // cell fits and again after the residue, whose RANSAC pieces are often facets of a surface
  // already there. Returns the grown owners of the surfaces it leaves (a round that merged
  // nothing changed no instance, so its growth is that of the result).
  auto mergeAdjacent = [&]() {
    for (int round = 0; round < o.merge_rounds; ++round) {
      auto owner = grown();
      const auto boundaries = commonBoundaries(udf, owner, growth.max_step);
      std::vector<const CommonBoundary*> order;
      for (const auto& b : boundaries)
        if (b.contacts >= min_contacts) order.push_back(&b);
      std::stable_sort(order.begin(), order.end(), [](auto* x, auto* y) { return x->contacts > y->contacts; });
      std::vector<int> root(instances.size());
      std::iota(root.begin(), root.end(), 0);
      auto find = [&](int i) {
        while (root[i] != i) i = root[i] = root[root[i]];
        return i;
      };
      // Each instance's own support points, gathered once per round (until it absorbs another).
      std::vector<std::optional<std::pair<FitPoints, bool>>> own_points(instances.size());
      auto ownPoints = [&](int i) -> const std::pair<FitPoints, bool>& {
        if (!own_points[i]) {
          bool input = false;
          FitPoints fp = preferredSupport(instances[i].seeds, &input);
          own_points[i].emplace(std::move(fp), input);
        }
        return *own_points[i];
      };
      int merged = 0;
      for (const CommonBoundary* b : order) {
        const int ra = find(b->a), rb = find(b->b);
        if (ra == rb) continue;
        const int ia = std::min(ra, rb), ib = std::max(ra, rb);
        Instance& A = instances[ia];
        Instance& B = instances[ib];
        std::vector<size_t> nodes = A.seeds;
        nodes.insert(nodes.end(), B.seeds.begin(), B.seeds.end());
        bool from_input = false;
        const FitPoints fp = preferredSupport(nodes, &from_input);
        // Each part must stay explained on its own: a union's mean is dominated by the larger
        // or better-sampled part and would let a fillet vanish into the face beside it. A union
        // of the part's own type or a simpler one may lose up to a tenth of a voxel on a part (a
        // narrow strip's own fit, a torus even more, follows exact samples far closer than the
        // union's can); a more flexible type must explain the part as well as its own surface.
        auto explains = [&](const Surface& surface, int index) {
          const Instance& part = instances[index];
          const auto& [own, input] = ownPoints(index);
          const double e = meanSurfaceDistance(surface, own.points);
          // Against the part's own surface on these same points (its recorded error may come
          // from other points: the input points where they were enough, or the cell's).
          const double e_own = meanSurfaceDistance(part.surface, own.points);
          double allowance = input ? tol.slack() : 0.05 * tol.voxel;
          if (surfaceSimplicity(surface.type) <= surfaceSimplicity(part.surface.type))
            allowance = std::max(allowance, 0.1 * tol.voxel);
          return e <= tol.surface() && e <= 1.5 * e_own + allowance;
        };
        auto accepted = [&](const std::optional<Surface>& s) {
          return s && meanSurfaceDistance(*s, fp.points) <= tol.surface() && explains(*s, ia) && explains(*s, ib);
        };
        // Same type: refit that type. Otherwise (one face split into cells that were fitted
        // apart, e.g. a narrow cone band fitted as two tori), or when that refit does not explain
        // both parts (narrow strips of a wide cylinder, each flat enough to pass as a plane): the
        // best type of the union.
        std::optional<Surface> refit;
        const bool same_type = A.surface.type == B.surface.type;
        if (same_type) refit = fitSurfaceOfType(A.surface.type, fp);
        if (!accepted(refit)) {
          refit.reset();
          if (b->contacts >= 10)
            if (auto best = bestSurface(fp, from_input ? tol.slack() : tol.projectedSlack())) refit = best->surface;
          // Two pieces of one type never become a torus: at coarse grids a ring of holes or
          // bosses (cylinders in contact through the blurred band) fits one.
          if (same_type && refit && refit->type == SurfaceType::Torus) continue;
          if (!accepted(refit)) continue;
        }
        A.surface = *refit;
        A.seeds = std::move(nodes);
        A.cells.insert(A.cells.end(), B.cells.begin(), B.cells.end());
        B.alive = false;
        B.seeds.clear();
        own_points[ia].reset();
        own_points[ib].reset();
        root[ib] = ia;
        ++merged;
      }
      r.merged_surfaces += merged;
      if (merged == 0) return owner;
    }
    return grown();
  };
  std::vector<int32_t> owner = mergeAdjacent();
  r.times.push_back({"grow and merge", since(t0)});

  // 3. The residue: band nodes no surface explains.
  t0 = Clock::now();
  if (o.residue_ransac) {
    // Band nodes that no surface took and that no surface owning a node close by (within 3
    // voxels) comes near (within the joint tolerance): nodes just off a fitted surface are
    // its UDF's blur near edges, not a missing face; but an infinite surface passing by far
    // from where it is supported explains nothing.
    std::vector<size_t> unowned;
    for (size_t v = 0; v < N; ++v)
      if (owner[v] < 0 && udf.data[4 * v] <= o.band) unowned.push_back(v);
    // Whether a surface owning a node within 3 voxels of node v passes within `bar` of q;
    // `owners` (optional) receives how many such surfaces there are (at most 8).
    auto explainedNear = [&](size_t v, const Vec3d& q, double bar, int* owners = nullptr) {
      const int i = int(v / (size_t(R) * R)), j = int((v / R) % R), k = int(v % R);
      int32_t checked[8];
      int count = 0;
      for (int dx = -3; dx <= 3; ++dx)
        for (int dy = -3; dy <= 3; ++dy)
          for (int dz = -3; dz <= 3; ++dz) {
            const int x = i + dx, y = j + dy, z = k + dz;
            if (x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
            const int32_t s = owner[(size_t(x) * R + y) * R + z];
            if (s < 0 || std::find(checked, checked + count, s) != checked + count) continue;
            if (surfaceDistance(instances[s].surface, q) <= bar) return true;
            if (count < 8) checked[count++] = s;
          }
      if (owners) *owners = count;
      return false;
    };
    std::vector<char> unexplained(unowned.size(), 0);
    tbb::parallel_for(size_t(0), unowned.size(), [&](size_t n) {
      unexplained[n] = !explainedNear(unowned[n], projectedPoint(udf, unowned[n]), tol.joint());
    });
    std::vector<size_t> residue;
    for (size_t i = 0; i < unowned.size(); ++i)
      if (unexplained[i]) residue.push_back(unowned[i]);
    std::vector<size_t> residue_kept;
    FitPoints fp = projectedPoints(udf, residue, thin, &residue_kept);
    // Input points that the surfaces around them do not come close to. A face only a few
    // voxels wide between two others (a low step, a narrow band) has no cell of its own, and
    // its band nodes are owned by or blurred into its neighbours; but its input points are
    // exact samples that sit voxels away from both. The bar is twice the inlier distance: the
    // fitted surfaces miss clean samples by a fraction of a voxel, and noise by its spread.
    // Points with no surface around at all are left out: their nodes are in the residue
    // already, and where the cells failed wholesale (half an occt-misc part's points) they
    // flood the RANSAC with pieces of many faces.
    const double point_bar = 2.0 * tol.inlier();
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
      fp.normals.push_back(points.hasNormals() ? Vec3d(points.normals[node_points[n].second].cast<double>())
                                               : projectedNormal(udf, v));
      residue_kept.push_back(v);
      ++r.residue_points;
    }
    RansacOptions ro;
    // About a 5 x 5 voxel patch (projected nodes are about one per voxel of surface).
    ro.min_inliers = 25;
    ro.max_surfaces = 32;
    // The residue is scattered over what the cells missed, often bits of several faces side
    // by side, and a torus bends through several of them (at R = 72 one covered a flange's
    // rim: its cylinder, fillet and chamfer). A missing fillet ring is rare by comparison.
    ro.most_flexible = SurfaceType::Cone;
    const auto found = ransacSurfaces(fp, tol, o.seed ^ 0x9e3779b97f4a7c15ULL, ro);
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
    for (const auto& inst : instances)
      for (size_t v : inst.seeds) claimable[v] = 0;
    owner = r.residue_surfaces > 0 ? mergeAdjacent() : grown();
  }
  r.times.push_back({"residue ransac", since(t0)});
  t0 = Clock::now();

  // A cell a few voxels tall holds too few input points for its fit, so its type was chosen
  // on projected nodes, whose UDF bends towards the faces beside it near an edge; a torus or
  // sphere follows that bend better than the cylinder the face is (the corner rounds of a
  // plate, a short hole). Grown over the whole face, the support holds enough exact samples
  // to choose again by bestSurface's rule among the types up to the one it has; the pieces of
  // one face that became the same surface then merge.
  {
    std::vector<std::vector<size_t>> owned(instances.size());
    for (size_t v = 0; v < N; ++v)
      if (owner[v] >= 0) owned[owner[v]].push_back(v);
    std::vector<std::optional<Surface>> simpler(instances.size());
    tbb::parallel_for(size_t(0), instances.size(), [&](size_t s) {
      const Instance& inst = instances[s];
      const int rank = surfaceSimplicity(inst.surface.type);
      if (!inst.alive || rank < surfaceSimplicity(SurfaceType::Sphere)) return;
      bool from_input = false;
      const FitPoints fp = preferredSupport(owned[s], &from_input);
      if (!from_input) return;
      const auto best = bestSurface(fp, tol.slack(), rank);
      if (best && surfaceSimplicity(best->surface.type) < rank && best->error <= tol.surface())
        simpler[s] = best->surface;
    });
    for (size_t s = 0; s < instances.size(); ++s)
      if (simpler[s]) {
        instances[s].surface = *simpler[s];
        instances[s].seeds = std::move(owned[s]);  // what it was chosen on, for the merge below
        ++r.simpler_types;
      }
    // The pieces of one face that were given flexible types apart (a chamfer cone split into
    // three tori) are now the same surface, and two coincident faces break the arrangement.
    if (r.simpler_types > 0) {
      owner = mergeAdjacent();
    }
  }

  // Final surfaces: the live instances, renumbered.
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
  for (size_t v = 0; v < N; ++v)
    if (owner[v] >= 0) {
      owner[v] = index[owner[v]];
      r.surfaces[owner[v]].nodes.push_back(v);
    }
  {
    std::vector<FitPoints> supports;
    std::vector<Surface> surfaces;
    for (const auto& s : r.surfaces) {
      supports.push_back(preferredSupport(s.nodes));
      surfaces.push_back(s.surface);
    }
    // A twentieth of a voxel: a fraction of a degree on a face, far below what a real tilt costs.
    r.snapped_axes = snapAxes(surfaces, supports, 0.05 * tol.voxel);
    for (size_t s = 0; s < r.surfaces.size(); ++s) {
      r.surfaces[s].surface = surfaces[s];
      r.surfaces[s].error = meanSurfaceDistance(surfaces[s], supports[s].points);
    }
  }

  r.times.push_back({"retype and merge", since(t0)});
  // 4. FF and curves along the common boundaries.
  t0 = Clock::now();
  const double joint = tol.joint();
  const auto boundaries = commonBoundaries(udf, owner, growth.max_step);
  // Each pair's curves on their own (in parallel), kept in the pairs' order.
  std::vector<std::vector<ReconstructedCurve>> pair_curves(boundaries.size());
  tbb::parallel_for(size_t(0), boundaries.size(), [&](size_t i) {
    const CommonBoundary& b = boundaries[i];
    if (b.contacts >= min_contacts)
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
  r.times.push_back({"curves", since(t0)});

  // 5. Vertices.
  t0 = Clock::now();
  findVertices(r, 2.0 * joint);
  r.times.push_back({"vertices", since(t0)});
  return r;
}

}  // namespace nvd::fit
