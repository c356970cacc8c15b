#pragma once
// Inside/outside of the part on the grid, from the unsigned distance field alone.
// The UDF says how far a node is from the surface but not on which side. Away from the
// surface the side is topological: the region {d > far} splits into connected components;
// those that reach the grid border are outside (the part sits well inside [-1,1]^3), the
// enclosed ones are inside the material. A sampled shell is not always closed at the band's
// depth: on a noisy scan the points leave gaps a little wider than 2 far, and the interior
// leaks through them. Such a leak is a neck far shallower than the region behind it, so the
// far region is flooded deepest first (fit/brep/depth_flood.h): a region whose only way to
// the border passes a neck basin_depth shallower than itself is inside, and the neck is split
// where the outside's and the inside's floods meet. Nodes with d <= far (the band, where the UDF's
// noise and the unknown wall thickness make the side uncertain) stay unknown. Thin walls
// (thinner than 2 far) have no inside node at all: a signed term from oriented points
// (buildSolid's point votes) has to cover them, and the UDF gives such points itself: the
// open ball of radius d around a node holds no surface, so a node known to be outside sees
// its foot point x + d g from outside, and -g is the outward normal there (+g for a node
// known to be inside). Both sides of a thin wall are seen from the outside region.
//
// An enclosed region is not always material: the void of a closed shell whose wall is thinner
// than the band (a tank, a hollow ball) is enclosed too. Where the input points carry outward
// normals, each one probes the far region a little beyond the band on both sides: an enclosed
// region its normals look into (front probes) far more often than away from (back probes) is
// a cavity, and outside.
#include <cstdint>

#include "core/geometry.h"
#include "core/grid.h"

namespace nvd::fit {

enum Occupancy : int8_t { kOutside = -1, kUnknown = 0, kInside = 1 };

struct OccupancyOptions {
  double far_voxels = 2.5;  // d > far_voxels * grid spacing is "away from the surface"
  // A far node whose way out passes a neck this much shallower than the node is inside. Open
  // space drains outward with d growing; the noisy UDF's ripples stay well below this.
  double basin_depth_voxels = 1.5;
  double depth_level_voxels = 0.1;  // the flood's depth quantum
  double probe_voxels = 1.5;   // the normals' probes land this far beyond the band
  double cavity_ratio = 4.0;   // front probes over back probes that make an enclosed region a cavity
  size_t min_cavity_probes = 20;
};

// -1 outside, +1 inside, 0 unknown, one channel, the UDF's resolution. Reads channel 0 (d).
// points (canonical, may be empty or without normals): their outward normals find cavities.
Grid3<int8_t> solidOccupancy(const UdfGrid& udf, const PointCloud& points = {}, const OccupancyOptions& options = {});

// Oriented points from the UDF: the foot point x + d g of every node with a known side and
// d <= (far + shell) voxels, with outward normal -g (outside node) or +g (inside node).
// Then `points` (the input, canonical; may be empty) oriented by their nearest such view
// point within `reach` voxels (kept normals are flipped to agree; points with no view point
// near are dropped) are appended. Feed the result to buildSolid as its points.
PointCloud orientedSurfacePoints(const UdfGrid& udf, const Grid3<int8_t>& occupancy, const PointCloud& points,
                                 const OccupancyOptions& options = {}, double shell_voxels = 1.5,
                                 double reach_voxels = 3.0);

struct OccupancyCounts {
  size_t inside = 0, outside = 0, unknown = 0;
};
OccupancyCounts countOccupancy(const Grid3<int8_t>& occupancy);

}  // namespace nvd::fit
