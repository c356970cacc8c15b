#pragma once
// Noise of a point cloud (standard deviation, canonical units). For a sample of points: the
// k nearest neighbours in their PCA frame, a quadric height field (normals/local_quadric.h)
// fitted to them, so curvature is not taken for noise, and the point's own height residual.
//
// A low quantile of the absolute residuals, scaled by that quantile of |N(0, 1)|, reads the
// noise off the neighbourhoods that lie on one smooth face: near edges, on thin walls and
// between the close bodies of an assembly one quadric cannot follow the points, and those
// neighbourhoods are many on a part with small features (the median read 0.013 on occt-misc's
// clean Axis_of_bearing, 1.7 voxels at R = 256; the 10 % quantile reads 0.0005). Where the
// noise is large against the neighbourhood, the quadric follows the noise and the estimate
// falls short (0.013 for a true 0.016): k grows until the neighbourhood's radius is several
// sigmas. With normals, a point's neighbourhood holds only points whose normals agree with its
// own in sign, so the other side of a thin wall is not read as noise.
#include "core/geometry.h"

namespace nvd::normals {

struct NoiseOptions {
  int neighbours = 20;        // k of the quadric on a clean or mildly noisy cloud
  double quantile = 0.1;      // of the absolute residuals
  double radius_sigmas = 4;   // k doubles while the median neighbourhood radius is below this many sigmas ...
  int max_neighbours = 40;    // ... up to this (80 took in thin walls' other sides: twice the noise)
  size_t samples = 2000;      // points whose residual is measured
};

double estimateNoise(const PointCloud& canonical, const NoiseOptions& options = {});

}  // namespace nvd::normals
