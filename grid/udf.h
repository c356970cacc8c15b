#pragma once
// Unsigned distance field and direction field on the R^3 node grid of core/grid.h, in the
// canonical frame: channel 0 = d (distance to the surface), channels 1..3 = g (unit vector
// from the node towards its closest surface point, i.e. -grad UDF).
//
// From a mesh: the exact point-triangle distance.
// From points: the distance to the union of per-point tangent disks (normal = PCA of the k
// nearest neighbours, or the input normal; radius = disk_radius_scale x distance to the k-th
// neighbour). Near the samples this follows the surface instead of the bumps of the raw
// nearest-point distance; beyond `band` it blends linearly into the nearest-point distance,
// reached at `blend_end`, because tangent disks say nothing reliable far away.
//
// GPU: primitives are binned into a uniform cell grid by counting sort, every cell gets a
// jump-flooded nearest-primitive seed, and every node scans exactly the cells within its seed
// distance (only near the surface; far nodes keep the seed distance, see far_field below).
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/grid.h"

namespace nvd::gpu {
class Context;
}

namespace nvd::grid {

struct UdfOptions {
  float band = 0.07f;              // pure tangent-disk distance up to here
  float blend_end = 0.105f;        // pure nearest-point distance from here on
  bool surface_aware = true;       // false: raw nearest-point distance (the baseline)
  bool use_input_normals = true;   // when the cloud has normals; else PCA normals
  // A cloud without normals gets estimated ones (normals/estimate_normals.h: sharp at edges,
  // where PCA disks blend two faces) before its UDF, when it is loaded through
  // grid/udf_input.h with use_input_normals; false: PCA disks, as the network was trained on.
  bool estimate_missing_normals = true;
  // A noisy cloud's points are moved onto their local surfaces before the UDF
  // (normals/denoise_points.h), when loaded through grid/udf_input.h with normals.
  bool denoise = true;
  int neighbours = 10;             // k of the kNN PCA and of the disk radius
  float disk_radius_scale = 0.45f;  // disk radius = scale x distance to the k-th neighbour
  int cell_nodes = 0;              // cell edge of the acceleration grid in nodes; 0: defaultUdfCellNodes
  // Nodes whose seed distance exceeds this keep the seed's distance instead of an exact
  // scan (points: at least blend_end, raw points: at least band; meshes: as given).
  float far_field = 0.105f;
  // Larger clouds are thinned to this many points (evenly through the file's order) before
  // the UDF: its cost grows faster than the point count (100k points: 17 s at 256^3 on
  // lavapipe, 1M: over 5 minutes), and 250k already samples a part far more densely than
  // the grid resolves. 0: no thinning.
  size_t max_points = 250000;
};

// The acceleration cell edge in nodes that UdfOptions::cell_nodes = 0 picks for R (grid/udf.cpp
// says how it was measured): about 0.047 in canonical units, 4-8 nodes, at most 0.065.
int defaultUdfCellNodes(int resolution);

// One tangent disk per input point: centre, radius, unit normal (sign arbitrary).
struct PointDisk {
  Vec3f centre;
  float radius = 0.f;
  Vec3f normal;
};

// GPU. Throws nvd::Error for an empty input, resolution < 2, or a grid over device limits.
UdfGrid computePointUdf(gpu::Context& context, const PointCloud& canonical, int resolution,
                        const UdfOptions& options = {});
UdfGrid computeMeshUdf(gpu::Context& context, const TriangleMesh& canonical, int resolution,
                       const UdfOptions& options = {});
// A cloud with normals: its UDF with those normals and with PCA normals (use_input_normals
// true and false), in one pass. Only the disks' normals differ, so the binning, the seeds,
// the candidate lists and the walk over them are shared, and each grid is the one
// computePointUdf gives. The network is trained on the PCA one; the fitting uses the other.
struct PointUdfPair {
  UdfGrid with_normals;
  UdfGrid pca_normals;
};
PointUdfPair computePointUdfPair(gpu::Context& context, const PointCloud& canonical, int resolution,
                                 const UdfOptions& options = {});
std::vector<PointDisk> computePointDisks(gpu::Context& context, const PointCloud& canonical, int resolution,
                                         const UdfOptions& options = {});

// CPU references: same definitions, exact everywhere (core/kd_tree.h; meshes by brute force, so
// keep those small). The point reference is grid/point_udf_nodes.h over the whole grid, which
// also evaluates any box of nodes.
UdfGrid computePointUdfReference(const PointCloud& canonical, int resolution, const UdfOptions& options = {});
UdfGrid computeMeshUdfReference(const TriangleMesh& canonical, int resolution);
std::vector<PointDisk> computePointDisksReference(const PointCloud& canonical, const UdfOptions& options = {});

}  // namespace nvd::grid
