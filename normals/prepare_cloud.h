#pragma once
// The cloud every later stage sees: the file's normals or estimated ones
// (normals/estimate_normals.h), and a noisy cloud's points moved onto their surfaces
// (normals/denoise_points.h). One function, so `nvd normals` shows what `nvd reconstruct` uses.
#include <string>

#include "core/geometry.h"
#include "normals/denoise_points.h"
#include "normals/estimate_normals.h"

namespace nvd::normals {

struct PrepareOptions {
  bool estimate_missing = true;  // a cloud without normals gets estimated ones
  bool denoise = true;           // a noisy cloud (with normals, given or estimated) is denoised
  double voxel = 0;              // the grid spacing the cloud will be sampled at (denoise's unit)
  NormalOptions normals;
  DenoiseOptions denoising;
};

struct PreparedCloud {
  PointCloud cloud;
  std::string normals = "none";  // "given", "estimated" or "none"
  NormalEstimate normal_estimate;  // when estimated (on the denoised points, where denoised)
  DenoiseReport denoise;
};

PreparedCloud prepareCloud(PointCloud cloud, const PrepareOptions& options);

}  // namespace nvd::normals
