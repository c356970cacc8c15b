#pragma once
// Normals for a cloud that has none, sharp at edges and oriented outward: the stage between
// reading the points and their UDF (grid/udf_input.h calls it for a bare cloud).
//
// Each point's normal is the plane of the flattest neighbourhood that contains it: among the
// local planes (normals/local_planes.h) of the point and of its `candidates` nearest
// neighbours, the one with the smallest RMS residual on which the point lies (within
// `inlier_rms` of that residual). Near an edge a neighbour farther inside the face wins over the
// point's own neighbourhood, which straddles the edge, so the normal is that face's instead of
// a blend of both. The normal is then refitted over the point's own neighbours that lie on the
// chosen plane. Noise tilts every plane: k grows until the cloud's noise (estimate_noise.h) is
// a small share of a neighbourhood's radius, since a plane over r with noise sigma tilts by
// about sigma / r.
#include <vector>

#include "core/geometry.h"
#include "normals/orient_normals.h"

namespace nvd::normals {

struct NormalOptions {
  int neighbours = 16;        // k of a local plane on a clean cloud: a stable plane, small against the faces
  int candidates = 32;        // the nearest points whose planes compete for a point (reach past an edge)
  int max_neighbours = 96;    // the most k grows to on a noisy cloud
  double noise_share = 0.1;   // noise sigma / median radius above this: k grows (sigma / r, the tilt)
  double noise = -1;          // the cloud's noise sigma where the caller has it; < 0: estimated here
  double inlier_rms = 2.5;    // a point lies on a plane within this many of the plane's RMS residuals ...
  double inlier_radius_share = 0.05;  // ... or this share of its radius (a clean flat patch has no residual)
  int min_refit_points = 6;   // fewer inliers than this keep the chosen plane's normal
  // A neighbourhood whose residual is within this factor of the cloud's median keeps its own
  // plane: it is as flat as the cloud's faces, noise included, so it straddles no edge.
  double flat_residual_factor = 1.5;
  // The sample spacing is the median distance to this nearest neighbour. The 4th bridges the
  // gaps of a randomly sampled cloud better, but fills walls that the nearest keeps open: on
  // Poisson-disk clouds of CAD parts it flipped 7 % of the screw's normals against 1.5 %.
  int spacing_neighbour = 1;
  OrientOptions orient;
};

// How a cloud's normals were estimated (model.json's "normals").
struct NormalEstimate {
  int neighbours = 0;                // the k used
  double spacing = 0;                // median distance to the spacing_neighbour-th nearest sample (canonical)
  size_t oriented_by_outside = 0;    // signs read off the cloud's occupancy
  size_t oriented_by_wall = 0;       // signs from the other side of a thin wall
  size_t oriented_by_neighbours = 0; // signs propagated from neighbours
  bool encloses_volume = false;      // false: an open sheet, signs only consistent
  double seconds = 0;
};

struct CloudNormals {
  std::vector<Vec3f> normals;  // unit, one per point
  NormalEstimate estimate;
};

// Throws nvd::Error for fewer than 4 points.
CloudNormals estimateNormals(const PointCloud& cloud, const NormalOptions& options = {});

}  // namespace nvd::normals
