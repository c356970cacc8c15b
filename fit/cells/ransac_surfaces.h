#pragma once
// Sequential RANSAC over a point set that no single primitive explains (a cell spanning two
// faces; the residue no fitted surface explains, reference notes 5.6's global RANSAC).
// Each round draws seed points, fits bestSurface to the seed's neighbourhood (radii cycling
// over 3, 6 and 12 voxels), counts inliers (distance < inlier tolerance) among the points
// still free, and keeps the candidate with most inliers; that candidate is refit on its
// inliers that are connected to the seed (inlier steps of at most 2 voxels), and its members
// leave the pool. Rounds stop when the best candidate has fewer than `min_inliers` members.
// A round's candidates are fitted in parallel; the result does not depend on the threads.
#include <cstdint>
#include <vector>

#include "fit/cells/fit_cell.h"

namespace nvd::fit {

struct RansacOptions {
  int iterations = 48;       // candidates per round
  int max_surfaces = 12;
  size_t min_inliers = 30;
  SurfaceType most_flexible = SurfaceType::Torus;  // no candidate type more flexible (bestSurface's order)
  // The unit of the seed radii and the inlier steps; 0: the voxel. Sparse input points (a
  // 10k-point cloud at R = 256 has one every two voxels) need their own spacing here, or a
  // seed's neighbourhood holds too few of them and an inlier step never reaches the next.
  double spacing = 0;
  // A round keeps, over the candidate with the most members, the simplest type among those
  // with at least this share of its members that also fit their own members as closely (then
  // the most members of that type); 0: the most members. Why: counted by members alone, a
  // 90-degree cone through two perpendicular walls and their corner beats either wall's plane
  // (pocket walls 5 voxels tall at R = 128); a plane patch of a curved face fits it worse than
  // the curved surface does, so it does not take the face apart.
  double simpler_share = 0;
};

// The share the residue and the completion use: a plane of one wall (N members) against a cone
// through two (2N), with a margin for their unequal lengths.
inline constexpr double kSimplerShare = 0.4;

std::vector<CellSurface> ransacSurfaces(const FitPoints& points, const FitTolerances& tolerances, uint64_t seed,
                                        const RansacOptions& options = {});


}  // namespace nvd::fit
