#pragma once
// A noisy cloud's points moved onto their surfaces, edges kept: the step between the normals
// and the UDF (grid/udf_input.h). At 1 % of the diagonal the noise is several voxels at
// R = 256, so the UDF's band, the cells' boundary and every fit see a shell voxels thick;
// averaging over a neighbourhood shrinks it by about sqrt(6 / members) per pass.
//
// Each point is projected onto the height quadric (normals/local_quadric.h) of its
// neighbours that lie on its own face: those whose normal agrees with the point's and that
// lie near its tangent plane. Neighbours across a sharp edge have the other face's normal, so
// the fit stays on one side and the edge is not rounded. A point whose fit is poor stays put.
#include <vector>

#include "core/geometry.h"

namespace nvd::normals {

struct DenoiseOptions {
  // A cloud whose noise sigma is below this many voxels is left as it is: the grid's own
  // tolerances (a fifth of a voxel and up) already absorb it.
  double min_noise_voxels = 0.25;
  int min_neighbours = 16;    // k on a mildly noisy cloud
  int max_neighbours = 96;    // the most k grows to (its radius must stay below the faces')
  double residual_target_voxels = 0.25;  // k grows until sigma * sqrt(6 / k) reaches this
  double normal_agreement_degrees = 30;  // a neighbour whose normal differs more is on another face (or side)
  double height_band_sigmas = 4;         // ... or one farther than this from the point's tangent plane
  int min_members = 12;                  // fewer agreeing neighbours: the point stays
  double max_shift_sigmas = 3;           // a projection farther than this is a bad fit: the point stays
  int passes = 1;  // more passes smooth further but do not come closer to the surface (measured)
  // The error a projection itself leaves is about sigma * sqrt(this / k): 0.29-0.38 sigma at
  // k = 96, measured along the true normals on six occt-misc parts at 0.5 % and 1 % noise.
  double projection_error_points = 12;
};

// What denoising did (model.json's "denoise").
struct DenoiseReport {
  bool applied = false;     // false: the noise was below min_noise_voxels (or no normals)
  double noise_before = 0;  // sigma (canonical units) of the input
  double noise_after = 0;   // what is left: the tolerance every later stage should allow
  int neighbours = 0;       // the k used
  size_t moved = 0;         // points projected (the rest stayed: too few agreeing neighbours)
  double median_shift = 0;  // median distance a moved point went (canonical)
  double seconds = 0;
};

struct DenoisedCloud {
  PointCloud cloud;  // the input's points moved, its normals kept
  DenoiseReport report;
};

// `cloud` must have one oriented normal per point (a thin wall's two sides face apart); `voxel` is the grid spacing the
// cloud will be sampled at and `noise` its estimated sigma (normals/estimate_noise.h).
DenoisedCloud denoisePoints(const PointCloud& cloud, double noise, double voxel, const DenoiseOptions& options = {});

}  // namespace nvd::normals
