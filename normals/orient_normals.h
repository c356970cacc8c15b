#pragma once
// Signs for unoriented normals, outward. The cloud's own occupancy decides where it can: the
// points are voxelised (voxels about one and a half sample spacings wide, dilated so the gaps
// between samples close), the empty voxels reachable from the grid's border are the outside,
// and a normal points to the side along which the outside comes first. Where both sides reach
// it alike (open sheets, walls thinner than two voxels), a ray along the normal looks for the
// wall's other side: the material lies toward the side met much sooner. The rest take the
// sign of their neighbours over the neighbour graph, most parallel first (Hoppe et al. 1992's
// tree, seeded by the decided points instead of one).
#include <vector>

#include "core/geometry.h"

namespace nvd::normals {

struct OrientOptions {
  double voxel_spacings = 1.5;   // voxel edge in median sample spacings: one sample or more per voxel of surface
  int dilation_voxels = 1;       // closes the holes between samples, so the outside does not leak in
  double reach_voxels = 6;       // how far along either side of a normal the outside is looked for
  // The outside must come this much sooner on one side to decide: a sheet dilated to three
  // voxels reaches it within a voxel of either side, a wall two voxels thick no longer does.
  double decisive_voxels = 2;
  // A neighbour this far off a point's tangent plane (sine of the angle) passes no sign: it
  // lies across a wall, where the normals are parallel but opposite.
  double max_off_plane = 0.5;
  // Undecided points: a ray along the normal meets the wall's other side (a sample within
  // hit_spacings of it) this many times sooner on one side than on the other: that side is
  // the material.
  double hit_spacings = 0.75;
  double wall_ratio = 1.5;
  int max_voxels_per_axis = 512; // the occupancy's memory: a coarser voxel for a very dense cloud
};

struct Orientation {
  std::vector<Vec3f> normals;        // unit, outward where it could be told
  size_t by_outside = 0;             // signs read off the occupancy
  size_t by_wall = 0;                // signs from the other side of a thin wall
  size_t by_neighbours = 0;          // signs propagated from a neighbour
  bool encloses_volume = false;      // the occupancy has an inside: the cloud bounds a solid
};

// `normals` unit (any sign), `neighbours` each point's nearest (normals/local_planes.h),
// `spacing` the median distance between neighbouring samples.
Orientation orientNormals(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                          const std::vector<std::vector<int>>& neighbours, double spacing,
                          const OrientOptions& options = {});

}  // namespace nvd::normals
