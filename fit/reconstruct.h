#pragma once
// The Fit half of Split-and-Fit on a UDF grid and its cells (grid/cells.h's labels):
//   1. projected points of every cell, one fit per cell in parallel (fit/cells/fit_cell.h);
//   2. surfaces grow into the boundary layer (fit/cells/grow_surfaces.h), and adjacent surfaces of
//      the same type that one primitive explains are merged; twice, as grow -> merge;
//   3. the residue (band nodes no surface took, and input points no surface near them comes
//      close to) goes through sequential RANSAC, which recovers faces whose cells were lost
//      to the boundary (a face a few voxels wide has none), and everything grows again;
//   4. FF from where grown surfaces meet; per pair, the intersection curves that run along
//      the common boundary, or a curve fitted to the boundary where there is none (tangent
//      joints); curve cells only add evidence;
//   5. vertices where curves end together (fit/topology/find_vertices.h).
// Everything stays in the canonical frame; the writers map it back to the user's units.
#include <cstdint>

#include "core/geometry.h"
#include "core/grid.h"
#include "fit/model/reconstruction.h"
#include "normals/denoise_points.h"

namespace nvd::fit {

struct ReconstructOptions {
  float band = 0.07f;           // the UDF band of the cells (grid/cells.h)
  double noise = -1;            // input noise sigma; < 0: estimated from the input points
  bool denoised = false;        // the points were denoised (FitTolerances::denoised)
  bool residue_ransac = true;
  bool use_input_points = true;  // fit on the input points of each node set too
  int merge_rounds = 2;
  uint64_t seed = 0;
};

// `options` for points that normals/denoise_points.h moved (`denoise`): the fit allows for the
// input's noise, not for the denoised points' smaller spread, whose error is a smooth wave
// shared by neighbours that tolerances for independent noise do not model (occt-misc's wedge_ok
// at 0.5 %: with the spread left, 0.37 sigma, as the noise, 24 planes for its 6; with the
// input's, 7), and marks them denoised. A noise already set is kept.
ReconstructOptions forDenoisedPoints(ReconstructOptions options, const normals::DenoiseReport& denoise);

// labels: cell id per node (0..cells-1, -1 elsewhere). points: the input cloud in the
// canonical frame (may be empty: a grid input), used for the noise estimate.
Reconstruction reconstruct(const UdfGrid& udf, const LabelGrid& labels, const PointCloud& points,
                           const ReconstructOptions& options = {});

}  // namespace nvd::fit
