// Stage 4b of fit::reconstruct (fit/reconstruct_stages.h): fragments the surfaces around them
// already explain are absorbed.
//
// Why: at scanner noise the boundary cuts spurious cells along edges and corners, and each
// gets a surface of its own (a thin cylinder along a convex edge, a sliver plane across a
// corner). Their points lie within the inlier distance (3 sigma of the noise) of the faces
// beside them, so the data cannot tell them from noise on those faces. The merges do not catch
// them: the fragment is often of another type, and a union's refit is not what is asked; the
// question is whether the fragment adds anything the neighbours do not already say. On
// denoised points a narrow face of the part lies that close too (a thin disc's rim and holes,
// 7 sigma tall), but its own surface fits it several times closer than the neighbours do,
// which an edge fragment's does not.
#include <algorithm>
#include <numeric>

#include "fit/cells/fit_cell.h"
#include "fit/cells/projected_points.h"
#include "fit/primitives/fit_plane.h"
#include "fit/reconstruct_stages.h"

namespace nvd::fit {

namespace {

// A fragment's share of points within the inlier distance of its neighbours for it to go.
constexpr double kAbsorbedShare = 0.9;
// On denoised points, a fragment the neighbours miss by more than this many sigmas on average,
// and by more than kOwnFitRatio times its own surface, is a face of its own. Measured at 1 %
// noise: edge fragments on occt-misc's screw and mal_tige 0.5-1.5 sigma and 1.2-3.8 times; the
// four holes and the rim of a thin disc 1.56-1.77 sigma and 3.4-7.1 times.
constexpr double kOwnFaceMissSigmas = 1.5;
constexpr double kOwnFitRatio = 3;
// Its points are sampled down to this many for the test.
constexpr size_t kMaxTestPoints = 2000;

// For every surface, the other surfaces owning a node within kExplainReach along an axis of one
// of its nodes.
std::vector<std::vector<int32_t>> neighbourSurfaces(const std::vector<int32_t>& owner, int R, size_t surface_count) {
  std::vector<std::vector<int32_t>> neighbours(surface_count);
  const int64_t strides[3] = {int64_t(R) * R, R, 1};
  for (size_t v = 0; v < owner.size(); ++v) {
    const int32_t s = owner[v];
    if (s < 0) continue;
    const int coordinate[3] = {int(v / (size_t(R) * R)), int((v / R) % R), int(v % R)};
    for (int axis = 0; axis < 3; ++axis)
      for (int step = -kExplainReach; step <= kExplainReach; ++step) {
        const int c = coordinate[axis] + step;
        if (step == 0 || c < 0 || c >= R) continue;
        const int32_t t = owner[size_t(int64_t(v) + step * strides[axis])];
        auto& list = neighbours[s];
        if (t >= 0 && t != s && std::find(list.begin(), list.end(), t) == list.end()) list.push_back(t);
      }
  }
  return neighbours;
}

// Per surface, the input points whose nearest node it owns, evenly thinned: exact samples of
// what it claims to be. Its projected nodes would not do: where a cell holds almost no input
// point (a wedge outside a corner fitted as a plane) they lie on no face at all.
std::vector<std::vector<Vec3d>> inputPointsOfEach(const std::vector<int32_t>& owner, size_t count,
                                                  const SupportPoints& support) {
  std::vector<std::vector<Vec3d>> points(count);
  for (const auto& [v, i] : support.nodePoints())
    if (owner[v] >= 0) points[owner[v]].push_back(support.points().points[i].cast<double>());
  for (auto& list : points) {
    if (list.size() <= kMaxTestPoints) continue;
    std::vector<Vec3d> thinned;
    for (size_t k : strideSubsample(list.size(), kMaxTestPoints)) thinned.push_back(list[k]);
    list = std::move(thinned);
  }
  return points;
}

// The live neighbour whose surface passes closest to q within `bar` (-1 if none), and that
// distance (`bar` if none).
std::pair<int32_t, double> closestExplaining(const std::vector<SurfaceInstance>& instances,
                                             const std::vector<int32_t>& neighbours, const Vec3d& q, double bar) {
  std::pair<int32_t, double> best{-1, bar};
  for (int32_t t : neighbours) {
    if (!instances[t].alive) continue;
    const double d = surfaceDistance(instances[t].surface, q);
    if (d <= best.second) best = {t, d};
  }
  return best;
}

// Whether the neighbours explain a fragment's points: at least kAbsorbedShare of them within
// the inlier distance, and on average as closely as a surface must to explain a cell
// (FitTolerances::surface, 2 sigma at noise) or as its own surface does. The second test
// keeps the other side of a wall thinner than the inlier distance, and a clean fillet a
// voxel or two in radius: each lies within it of the faces beside it, but its own surface
// passes through its points. On denoised points a fragment the neighbours miss by more than
// kOwnFaceMissSigmas sigmas and by more than kOwnFitRatio times its own fit stays.
bool neighboursExplain(const std::vector<SurfaceInstance>& instances, size_t s, const std::vector<int32_t>& neighbours,
                       const std::vector<Vec3d>& points, const FitTolerances& tol) {
  const double bar = tol.inlier();
  size_t explained = 0;
  double neighbour_sum = 0, own_sum = 0;
  for (const Vec3d& p : points) {
    const auto [t, d] = closestExplaining(instances, neighbours, p, bar);
    explained += t >= 0;
    neighbour_sum += d;
    own_sum += surfaceDistance(instances[s].surface, p);
  }
  const double n = double(points.size());
  if (tol.denoised && neighbour_sum > kOwnFaceMissSigmas * tol.noise * n && neighbour_sum > kOwnFitRatio * own_sum)
    return false;
  return double(explained) >= kAbsorbedShare * n && neighbour_sum <= std::max(own_sum, tol.surface() * n);
}

}  // namespace

int absorbFragments(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                    const SupportPoints& support, const FitTolerances& tol) {
  const UdfGrid& udf = support.udf();
  const std::vector<std::vector<size_t>> owned = nodesOfEachSurface(owner, instances.size());
  const auto neighbours = neighbourSurfaces(owner, udf.resolution, instances.size());
  const auto points = inputPointsOfEach(owner, instances.size(), support);
  // Smallest first: a fragment that goes explains nothing after, and the large faces it
  // leaves to are the last to be judged.
  std::vector<size_t> order(instances.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return owned[a].size() < owned[b].size(); });
  const double bar = tol.inlier();
  int absorbed = 0;
  for (size_t s : order) {
    if (!instances[s].alive || owned[s].empty()) continue;
    // A surface no input point lies on goes (a speck with no neighbour too), and at noise one
    // with fewer than a surface fit needs. Else it stays unless the neighbours explain its
    // points, however few: a clean hole a voxel or two in radius shows in a handful of exact
    // samples, and a noisy corner's sliver plane in a handful of stray ones.
    const bool unsupported =
        points[s].empty() || (tol.noiseSetsInlier() && points[s].size() < kMinInputPoints);
    if (!unsupported && (neighbours[s].empty() || !neighboursExplain(instances, s, neighbours[s], points[s], tol)))
      continue;
    instances[s].alive = false;
    // Its nodes seed the neighbours that explain them: they were its cells' or claimed, so
    // growth alone would leave them to nobody.
    for (size_t v : owned[s])
      if (const int32_t t = closestExplaining(instances, neighbours[s], projectedPoint(udf, v), bar).first; t >= 0)
        instances[t].seeds.push_back(v);
    ++absorbed;
  }
  return absorbed;
}

}  // namespace nvd::fit
