#pragma once
// What the udf/boundary/cells commands accept as INPUT: a point cloud or a mesh (any format
// io/readers.h knows; moved into the canonical frame) whose UDF is computed on the GPU, or an
// (R,R,R,4) float32 .npy UDF grid written by `nvd udf`.
#include <string>

#include "core/frame.h"
#include "core/grid.h"
#include "grid/udf.h"
#include "normals/prepare_cloud.h"

namespace nvd::gpu {
class Context;
}

namespace nvd::grid {

struct UdfInput {
  UdfGrid udf;
  CanonicalFrame frame;  // input units -> the grid's canonical frame (identity for a grid)
  PointCloud points;     // the input's points (a mesh's vertices) in the canonical frame; empty for a grid
  std::string kind;  // "point cloud", "mesh" or "udf grid"
  size_t elements = 0;  // points or triangles (0 for a grid)
  bool input_normals = false;  // the UDF used the cloud's own normals (UdfOptions::use_input_normals)
  // The same points' UDF with PCA normals, where it was asked for and `udf` used the cloud's
  // normals (the network's features, pipeline::boundaryOf); else empty.
  UdfGrid pca_udf;
  double seconds = 0;   // UDF computation time (both grids), the normals' estimate included
  // Where points.normals came from: "given" (the file's), "estimated" (below), or "none".
  std::string normals = "none";
  normals::NormalEstimate normal_estimate;  // when estimated
  normals::DenoiseReport denoise;           // whether the points were moved onto their surfaces
};

// `given_frame` replaces the input's bounding-box frame (ignored for a grid, which is already
// canonical). with_pca_udf: a cloud whose UDF uses its normals also gets pca_udf, from the
// same pass (computePointUdfPair).
UdfInput loadOrComputeUdf(gpu::Context& context, const std::string& path, int resolution,
                          const UdfOptions& options = {}, const CanonicalFrame* given_frame = nullptr,
                          bool with_pca_udf = false);

// The UDF of in.points (canonical) into in.udf, and in.pca_udf as above; sets input_normals.
// A cloud without normals first gets estimated ones where options.estimate_missing_normals
// and use_input_normals say so (in.normals, in.normal_estimate).
void computeCloudUdf(gpu::Context& context, UdfInput& in, int resolution, const UdfOptions& options,
                     bool with_pca_udf);

}  // namespace nvd::grid
