#pragma once
// The stages fit::reconstruct runs in order (fit/reconstruct.h), each on its own: the surface
// instances of the cells, their growth and merging, the residue, the simpler types, the final
// surfaces, the curves.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/grid.h"
#include "fit/primitives/fit_points.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/cells/grow_surfaces.h"
#include "fit/reconstruct.h"
#include "fit/model/reconstruction.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// A surface while the stages refine it.
struct SurfaceInstance {
  Surface surface;
  std::vector<size_t> seeds;  // nodes it was fitted on (cells, RANSAC members)
  std::vector<int> cells;
  bool residue = false;
  bool alive = true;
};

// The points the surface of a node set is fitted on: its projected nodes (thinned) and the
// input points that fall on those nodes (exact samples where the projected nodes carry the
// UDF's error).
class SupportPoints {
 public:
  // thin: projected points closer than this are thinned (fit/cells/projected_points.h).
  SupportPoints(const UdfGrid& udf, const PointCloud& points, bool use_input_points, double thin);
  // `projected` (optional) receives how many of them are projected nodes (they come first).
  FitPoints of(const std::vector<size_t>& nodes, size_t* projected = nullptr) const;
  // The ones to fit on (fit/cells/fit_cell.h's preferredFitPoints).
  FitPoints preferred(const std::vector<size_t>& nodes, bool* from_input = nullptr) const;
  // (nearest node, input point index) of every input point inside the grid, sorted.
  const std::vector<std::pair<size_t, int>>& nodePoints() const { return node_points_; }
  const UdfGrid& udf() const { return udf_; }
  const PointCloud& points() const { return points_; }
  double thin() const { return thin_; }
  // The input point i's normal, or the UDF's at node v when the input has none.
  Vec3d normalOf(int i, size_t v) const;

 private:
  const UdfGrid& udf_;
  const PointCloud& points_;
  double thin_;
  std::vector<std::pair<size_t, int>> node_points_;
};

// Stage 1: one fit per cell (in parallel); a cell of several surfaces gives each the cell's
// nodes closest to it within the inlier distance. Counts the cells by kind into r.
std::vector<SurfaceInstance> cellInstances(const LabelGrid& labels, const SupportPoints& support,
                                           const FitTolerances& tol, uint64_t seed, Reconstruction& r);

// Stage 2: surfaces grow into the band nodes `claimable` marks (fit/cells/grow_surfaces.h), and
// adjacent surfaces whose union one surface explains become that surface.
class SurfaceGrowth {
 public:
  SurfaceGrowth(const SupportPoints& support, const FitTolerances& tol, float band, int merge_rounds,
                const std::vector<SurfaceInstance>& instances);
  // The owner of every node after growing the live instances from their seeds.
  std::vector<int32_t> grown(const std::vector<SurfaceInstance>& instances) const;
  // Merge rounds until one merges nothing; the grown owners of the surfaces it leaves.
  // Adds the merges to r.merged_surfaces.
  std::vector<int32_t> mergeAdjacent(std::vector<SurfaceInstance>& instances, Reconstruction& r) const;
  // Surfaces of one type that share no boundary but lie on one surface (the disjoint patches
  // of a sphere cut by a box, two coplanar faces apart) merge when their union explains
  // each, as an adjacent pair's must; returns how many merged. The ground truth of primitives
  // counts such faces as one surface.
  int mergeDisjoint(std::vector<SurfaceInstance>& instances) const;
  // Nodes the instances' seeds hold are no longer claimable by growth.
  void claimSeeds(const std::vector<SurfaceInstance>& instances);
  const GrowthOptions& options() const { return growth_; }

 private:
  int mergeRound(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner) const;
  const SupportPoints& support_;
  FitTolerances tol_;
  int merge_rounds_;
  GrowthOptions growth_;
  std::vector<uint8_t> claimable_;
};

// The longest step between neighbouring nodes of one surface's support: growth does not jump
// a gap wider than this to another sheet of the surface, and common boundaries link over it.
inline double boundaryStep(const FitTolerances& tol) { return 3.0 * tol.voxel; }

// How far around a node (in nodes, each way) the surfaces that could explain it are looked for,
// and at most how many distinct ones.
inline constexpr int kExplainReach = 3;
inline constexpr int kMaxNearbyOwners = 8;

// Whether a surface owning a node within kExplainReach of node v passes within `bar` of q;
// `owners` (optional) receives how many distinct such surfaces there are (at most
// kMaxNearbyOwners). An infinite surface explains only near where it is supported. With a
// `normal` (unit, either sign), a surface explains q only where its own normal there is within
// acos(min_cos) of it: a wall's samples next to the floor's edge are the wall's.
bool explainedByOwnerNear(const std::vector<int32_t>& owner, int R, size_t v, const Vec3d& q, double bar,
                          const std::function<const Surface&(int32_t)>& surface_of, int* owners = nullptr,
                          const Vec3d* normal = nullptr, double min_cos = 0);

// The nodes each surface owns (owner: per node, a surface index below `count` or -1).
std::vector<std::vector<size_t>> nodesOfEachSurface(const std::vector<int32_t>& owner, size_t count);

// Adjacent surfaces merge only where they meet at this many nodes.
inline constexpr int64_t kMinContacts = 3;

// Stage 3: band nodes no surface took and input points no surface near them explains go
// through sequential RANSAC; a piece of a surface already there joins it, the others are new
// instances. Counts them into r.
void addResidueSurfaces(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                        const SupportPoints& support, const FitTolerances& tol, float band, uint64_t seed,
                        Reconstruction& r);

// Stage 4: flexible surfaces whose grown support holds enough input points choose their type
// again among the simpler ones; returns how many changed (their seeds become that support).
int simplerTypes(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                 const SupportPoints& support, const FitTolerances& tol);

// Stage 4b: a surface whose input points the surfaces owning nodes beside it explain (90 % of
// them within the inlier distance, and on average within FitTolerances::surface or as close
// as its own surface) adds nothing the input shows; so does one with no input point, and at
// noise one with fewer than kMinInputPoints (at the spurious cells along edges and corners).
// It goes, and its nodes seed the neighbour closest to each. Smallest first; returns how many
// went. The owners must be those the instances grew to.
int absorbFragments(std::vector<SurfaceInstance>& instances, const std::vector<int32_t>& owner,
                    const SupportPoints& support, const FitTolerances& tol);

// Stage 5: the live instances as the model's surfaces, renumbered (owner too), with their
// nodes, axes snapped and errors measured on their supports.
void finalSurfaces(const std::vector<SurfaceInstance>& instances, std::vector<int32_t>& owner,
                   const SupportPoints& support, const FitTolerances& tol, Reconstruction& r);

// Stage 6: FF and the curves along the surfaces' common boundaries.
void curvesAlongBoundaries(const UdfGrid& udf, const std::vector<int32_t>& owner, double max_step,
                           const FitTolerances& tol, Reconstruction& r);

}  // namespace nvd::fit
