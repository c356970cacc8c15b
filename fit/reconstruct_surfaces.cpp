// fit::reconstruct's first stages (fit/reconstruct_stages.h): the support points, the cells'
// instances, their growth and merging.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "fit/cells/common_boundaries.h"
#include "fit/cells/fit_cell.h"
#include "fit/cells/projected_points.h"
#include "fit/reconstruct_stages.h"
#include "fit/cells/two_sided_share.h"

namespace nvd::fit {

namespace {

// A merged surface explains a part (explains() below) when its mean distance to the part's
// points is within kMergeErrorGrowth of the part's own surface's, plus an allowance: the
// fitting slack on input points, kMergeAllowanceVoxels on projected nodes, and at least
// kSimplerMergeAllowanceVoxels when the union is of the part's type or simpler.
constexpr double kMergeErrorGrowth = 1.5;
constexpr double kMergeAllowanceVoxels = 0.05;
constexpr double kSimplerMergeAllowanceVoxels = 0.1;
// The first look of mergeDisjoint() at a part's points takes about this many.
constexpr size_t kDisjointFirstLookPoints = 300;

// Seeds of every live instance written into a fresh owner grid.
std::vector<int32_t> seedOwners(size_t nodes, const std::vector<SurfaceInstance>& instances) {
  std::vector<int32_t> owner(nodes, -1);
  for (size_t s = 0; s < instances.size(); ++s)
    if (instances[s].alive)
      for (size_t v : instances[s].seeds) owner[v] = int32_t(s);
  return owner;
}

std::vector<Surface> surfacesOf(const std::vector<SurfaceInstance>& instances) {
  std::vector<Surface> s;
  for (const auto& i : instances) s.push_back(i.surface);
  return s;
}

// A cell needs this many projected points for a fit.
constexpr size_t kMinCellPoints = 10;
// Two pieces merge into the best type of their union (not only their own type's refit) only
// where they meet at this many nodes.
constexpr int64_t kMinContactsForNewType = 10;

}  // namespace

SupportPoints::SupportPoints(const UdfGrid& udf, const PointCloud& points, bool use_input_points, double thin)
    : udf_(udf), points_(points), thin_(thin) {
  const int R = udf.resolution;
  // Input points by their nearest grid node, so every node set also brings the input
  // points that fall on it.
  if (use_input_points)
    for (size_t i = 0; i < points.size(); ++i) {
      int idx[3];
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        idx[a] = int(std::lround((double(points.points[i][a]) + 1.0) * 0.5 * (R - 1)));
        inside = inside && idx[a] >= 0 && idx[a] < R;
      }
      if (inside) node_points_.push_back({(size_t(idx[0]) * R + idx[1]) * R + idx[2], int(i)});
    }
  std::sort(node_points_.begin(), node_points_.end());
}

Vec3d SupportPoints::normalOf(int i, size_t v) const {
  return points_.hasNormals() ? Vec3d(points_.normals[i].cast<double>()) : projectedNormal(udf_, v);
}

FitPoints SupportPoints::of(const std::vector<size_t>& nodes, size_t* projected) const {
  FitPoints fp = projectedPoints(udf_, nodes, thin_);
  if (projected) *projected = fp.size();
  if (node_points_.empty()) return fp;
  for (size_t v : nodes) {
    auto it = std::lower_bound(node_points_.begin(), node_points_.end(), std::pair<size_t, int>{v, -1});
    for (; it != node_points_.end() && it->first == v; ++it) {
      fp.points.push_back(points_.points[it->second].cast<double>());
      fp.normals.push_back(normalOf(it->second, v));
    }
  }
  return fp;
}

FitPoints SupportPoints::preferred(const std::vector<size_t>& nodes, bool* from_input) const {
  // Two statements on purpose: as arguments of one call, the count could be read before
  // of() has set it.
  size_t projected = 0;
  const FitPoints support = of(nodes, &projected);
  return preferredFitPoints(support, projected, from_input);
}

std::vector<SurfaceInstance> cellInstances(const LabelGrid& labels, const SupportPoints& support,
                                           const FitTolerances& tol, uint64_t seed, Reconstruction& r) {
  const UdfGrid& udf = support.udf();
  int cells = 0;
  for (int32_t l : labels.data) cells = std::max(cells, l + 1);
  std::vector<std::vector<size_t>> cell_nodes(cells);
  for (size_t v = 0; v < udf.nodeCount(); ++v)
    if (labels.data[v] >= 0) cell_nodes[labels.data[v]].push_back(v);
  std::vector<CellFit> fits(cells);
  tbb::parallel_for(0, cells, [&](int c) {
    size_t projected = 0;
    const FitPoints fp = support.of(cell_nodes[c], &projected);
    if (projected >= kMinCellPoints)
      fits[c] = fitCell(fp, projected, twoSidedShare(udf, cell_nodes[c]), tol, seed * 1000003ULL + uint64_t(c));
  });
  r.cells = cells;
  std::vector<SurfaceInstance> instances;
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
  return instances;
}

SurfaceGrowth::SurfaceGrowth(const SupportPoints& support, const FitTolerances& tol, float band, int merge_rounds,
                             const std::vector<SurfaceInstance>& instances)
    : support_(support), tol_(tol), merge_rounds_(merge_rounds) {
  const UdfGrid& udf = support.udf();
  const size_t N = udf.nodeCount();
  claimable_.assign(N, 0);
  const std::vector<int32_t> seeds = seedOwners(N, instances);
  for (size_t v = 0; v < N; ++v) claimable_[v] = seeds[v] < 0 && udf.data[4 * v] <= band;
  growth_.accept = tol.inlier();
  growth_.max_step = boundaryStep(tol);
}

std::vector<int32_t> SurfaceGrowth::grown(const std::vector<SurfaceInstance>& instances) const {
  std::vector<int32_t> owner = seedOwners(support_.udf().nodeCount(), instances);
  growSurfaces(support_.udf(), surfacesOf(instances), owner, claimable_, growth_);
  return owner;
}

void SurfaceGrowth::claimSeeds(const std::vector<SurfaceInstance>& instances) {
  for (const auto& inst : instances)
    for (size_t v : inst.seeds) claimable_[v] = 0;
}

// Run after the cell fits and again after the residue, whose RANSAC pieces are often facets of
// a surface already there. A round that merged nothing changed no instance, so its growth is
// that of the result.
std::vector<int32_t> SurfaceGrowth::mergeAdjacent(std::vector<SurfaceInstance>& instances, Reconstruction& r) const {
  for (int round = 0; round < merge_rounds_; ++round) {
    auto owner = grown(instances);
    const int merged = mergeRound(instances, owner);
    r.merged_surfaces += merged;
    if (merged == 0) return owner;
  }
  return grown(instances);
}

namespace {

// Whether the union of two instances may replace them: each part must stay explained on its
// own, since a union's mean is dominated by the larger or better-sampled part and would let a
// fillet vanish into the face beside it. A union of the part's own type or a simpler one may
// lose up to a tenth of a voxel on a part (a narrow strip's own fit, a torus even more,
// follows exact samples far closer than the union's can); a more flexible type must explain
// the part as well as its own surface. Each instance's own support points are gathered once
// (until it absorbs another: forget()).
class MergeJudge {
 public:
  MergeJudge(const SupportPoints& support, const FitTolerances& tol, const std::vector<SurfaceInstance>& instances)
      : support_(support), tol_(tol), instances_(instances), own_points_(instances.size()) {}

  const std::pair<FitPoints, bool>& ownPoints(int i) {
    if (!own_points_[i]) {
      bool input = false;
      FitPoints fp = support_.preferred(instances_[i].seeds, &input);
      own_points_[i].emplace(std::move(fp), input);
    }
    return *own_points_[i];
  }

  bool explains(const Surface& surface, int index) {
    const SurfaceInstance& part = instances_[index];
    const auto& [own, input] = ownPoints(index);
    const double e = meanSurfaceDistance(surface, own.points);
    // Against the part's own surface on these same points (its recorded error may come
    // from other points: the input points where they were enough, or the cell's).
    const double e_own = meanSurfaceDistance(part.surface, own.points);
    double allowance = input ? tol_.slack() : kMergeAllowanceVoxels * tol_.voxel;
    if (surfaceSimplicity(surface.type) <= surfaceSimplicity(part.surface.type))
      allowance = std::max(allowance, kSimplerMergeAllowanceVoxels * tol_.voxel);
    return e <= tol_.surface() && e <= kMergeErrorGrowth * e_own + allowance;
  }

  // union_points: the support points of both parts' seeds together.
  bool accepted(const std::optional<Surface>& s, const FitPoints& union_points, int a, int b) {
    return s && meanSurfaceDistance(*s, union_points.points) <= tol_.surface() && explains(*s, a) && explains(*s, b);
  }

  void forget(int i) { own_points_[i].reset(); }

 private:
  const SupportPoints& support_;
  const FitTolerances& tol_;
  const std::vector<SurfaceInstance>& instances_;
  std::vector<std::optional<std::pair<FitPoints, bool>>> own_points_;
};

// B joins A (its seeds, cells and the union's surface).
void absorb(SurfaceInstance& A, SurfaceInstance& B, Surface surface, std::vector<size_t> nodes) {
  A.surface = std::move(surface);
  A.seeds = std::move(nodes);
  A.cells.insert(A.cells.end(), B.cells.begin(), B.cells.end());
  B.alive = false;
  B.seeds.clear();
}

}  // namespace

int SurfaceGrowth::mergeRound(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner) const {
  const FitTolerances& tol = tol_;
  const auto boundaries = commonBoundaries(support_.udf(), owner, growth_.max_step);
  std::vector<const CommonBoundary*> order;
  for (const auto& b : boundaries)
    if (b.contacts >= kMinContacts) order.push_back(&b);
  std::stable_sort(order.begin(), order.end(), [](auto* x, auto* y) { return x->contacts > y->contacts; });
  std::vector<int> root(instances.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  MergeJudge judge(support_, tol, instances);
  int merged = 0;
  for (const CommonBoundary* b : order) {
    const int ra = find(b->a), rb = find(b->b);
    if (ra == rb) continue;
    const int ia = std::min(ra, rb), ib = std::max(ra, rb);
    SurfaceInstance& A = instances[ia];
    SurfaceInstance& B = instances[ib];
    std::vector<size_t> nodes = A.seeds;
    nodes.insert(nodes.end(), B.seeds.begin(), B.seeds.end());
    bool from_input = false;
    const FitPoints fp = support_.preferred(nodes, &from_input);
    // Same type: refit that type. Otherwise (one face split into cells that were fitted
    // apart, e.g. a narrow cone band fitted as two tori), or when that refit does not explain
    // both parts (narrow strips of a wide cylinder, each flat enough to pass as a plane): the
    // best type of the union.
    std::optional<Surface> refit;
    const bool same_type = A.surface.type == B.surface.type;
    if (same_type) refit = fitSurfaceOfType(A.surface.type, fp);
    if (!judge.accepted(refit, fp, ia, ib)) {
      refit.reset();
      if (b->contacts >= kMinContactsForNewType)
        if (auto best = bestSurface(fp, from_input ? tol.slack() : tol.projectedSlack())) refit = best->surface;
      // Two pieces of one type never become a torus: at coarse grids a ring of holes or
      // bosses (cylinders in contact through the blurred band) fits one.
      if (same_type && refit && refit->type == SurfaceType::Torus) continue;
      if (!judge.accepted(refit, fp, ia, ib)) continue;
    }
    absorb(A, B, *refit, std::move(nodes));
    judge.forget(ia);
    judge.forget(ib);
    root[ib] = ia;
    ++merged;
  }
  return merged;
}

int SurfaceGrowth::mergeDisjoint(std::vector<SurfaceInstance>& instances) const {
  MergeJudge judge(support_, tol_, instances);
  // A first look on a few hundred of each part's points: the other part's surface must pass
  // near them before the union is fitted.
  auto near = [&](const Surface& surface, int index) {
    const std::vector<Vec3d>& points = judge.ownPoints(index).first.points;
    if (points.empty()) return false;
    const size_t stride = std::max<size_t>(1, points.size() / kDisjointFirstLookPoints);
    double sum = 0;
    size_t n = 0;
    for (size_t k = 0; k < points.size(); k += stride, ++n) sum += surfaceDistance(surface, points[k]);
    return sum / double(n) <= tol_.surface();
  };
  int merged = 0;
  for (size_t a = 0; a < instances.size(); ++a) {
    for (size_t b = a + 1; b < instances.size() && instances[a].alive; ++b) {
      SurfaceInstance& A = instances[a];
      SurfaceInstance& B = instances[b];
      if (!B.alive || A.surface.type != B.surface.type || A.surface.type == SurfaceType::Other) continue;
      if (!near(A.surface, int(b)) || !near(B.surface, int(a))) continue;
      std::vector<size_t> nodes = A.seeds;
      nodes.insert(nodes.end(), B.seeds.begin(), B.seeds.end());
      const FitPoints fp = support_.preferred(nodes);
      const std::optional<Surface> refit = fitSurfaceOfType(A.surface.type, fp);
      if (!judge.accepted(refit, fp, int(a), int(b))) continue;
      absorb(A, B, *refit, std::move(nodes));
      judge.forget(int(a));
      judge.forget(int(b));
      ++merged;
    }
  }
  return merged;
}

}  // namespace nvd::fit
