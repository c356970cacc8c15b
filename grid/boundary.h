#pragma once
// Boundary masks (1 = Voronoi boundary voxel) from any of three sources behind one call:
//   Network  - NVD-Net (net::predictBoundary over the Vulkan U-Net backend; needs weights),
//   Analytic - no weights: discontinuities of the direction field (see analyticBoundary),
//   File     - a ground-truth .npy: uint8 (R,R,R) mask, or int32 (R,R,R) primitive labels
//              (boundary where a 6-neighbour carries a different label).
#include <string>

#include "core/grid.h"

namespace nvd::gpu {
class Context;
}

namespace nvd::grid {

enum class BoundarySource { Network, Analytic, File };

struct BoundaryOptions {
  BoundarySource source = BoundarySource::Analytic;
  std::string path;      // File: the .npy; Network: the weight file
  float band = 0.07f;    // only band voxels can be boundary (Analytic) / patches skipped (Network)
  // Analytic: a band voxel is boundary when g turns by more than this between it and a band
  // 26-neighbour, per unit of neighbour distance in voxels.
  float max_turn_degrees = 5.f;
  // Network: the authors' 4-pass flip test-time augmentation (net/inference.h). Off by default:
  // on four synthetic test parts it scored no better in `nvd eval` than one pass (surface F1
  // 0.39 against 0.42, topology FE 0.36 against 0.43) and took 4x as long (112-180 s against
  // 30-45 s at R = 256 on two cores; bench/results/network.md).
  bool flip_tta = false;
};

// Parses "nvd" / "analytic" / anything else as a .npy path.
BoundaryOptions boundaryOptionsFromFlag(const std::string& flag);

BoundaryMask computeBoundary(gpu::Context& context, const UdfGrid& udf, const BoundaryOptions& options);

// First-derivative discontinuity of the UDF (paper 4.1, "Discontinuity over UDF"): where the
// closest primitive changes, g jumps (two planes meeting: by their dihedral angle), while
// over one primitive it turns slowly (a plane: not at all; a curved surface of radius r:
// 1/(r +- d) radians per unit length, about 1 degree per voxel for r = 60 voxels). Around a
// convex edge, outside the solid, g sweeps through the edge's angle over a short arc: at
// distance d it turns by voxel/d radians per voxel, > 5 degrees up to d = 11 voxels, so the
// whole wedge inside the 0.07 band (9 voxels at R = 256) becomes boundary and separates the
// two faces. g is compared as a line (|g.h|): it flips sign across the surface itself, where
// both sides belong to the same cell (limitation: the two faces of a wall thinner than
// 2 x band meet at a sign flip too and are not separated). The rate threshold
// `max_turn_degrees` is the one knob. CPU (one pass, TBB).
BoundaryMask analyticBoundary(const UdfGrid& udf, float band = 0.07f, float max_turn_degrees = 5.f);

BoundaryMask boundaryFromNpy(const std::string& path, int resolution);

// NVD-Net through net/inference.h; throws nvd::Error when this build has no network.
BoundaryMask networkBoundary(gpu::Context& context, const UdfGrid& udf, const BoundaryOptions& options);
bool networkBoundaryAvailable();

}  // namespace nvd::grid
