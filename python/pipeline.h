#pragma once
// The pipeline calls behind the Python module, in plain C++ (no Python types): the chain
// `nvd reconstruct` runs too (pipeline/run_reconstruction.h), on a point cloud that is
// already in memory. Every call that touches the GPU holds the module's one engine context
// under a lock, so Python threads that released the GIL cannot submit to its queue together.
#include <nlohmann/json.hpp>
#include <string>

#include "core/frame.h"
#include "core/geometry.h"
#include "core/grid.h"

namespace nvd::python {

// The points in user units; they are validated (io/validate.h) and moved into the canonical
// frame of their bounding box, which `frame` receives. Throws nvd::Error naming `source`.
PointCloud canonicalPoints(PointCloud points, const std::string& source, CanonicalFrame& frame);

// UDF + direction field of canonical points on the R^3 grid (grid/udf.h).
UdfGrid pointUdf(const PointCloud& canonical, int resolution);

// grid/boundary.h's sources: "analytic", "nvd" (needs `weights`), or a .npy path.
BoundaryMask boundaryMask(const UdfGrid& udf, const std::string& source, const std::string& weights);

struct ReconstructRequest {
  int resolution = 256;
  std::string boundary;  // "" = pipeline::defaultBoundaryFlag
  std::string weights;  // for boundary "nvd"
  bool solid = true;    // build the B-Rep solid and its STEP file
  uint64_t seed = 0;
};

struct ReconstructResult {
  nlohmann::json model;  // what model.json holds (fit/output/write_reconstruction.h), user units
  std::string step;      // model.step's bytes; empty without a solid
};

// grid::checkResolution: the range `nvd reconstruct --resolution` accepts too.
void checkResolution(int resolution);

// The whole pipeline on canonical points (canonicalPoints) and their frame: UDF, boundary,
// cells, fit, topology, solid; the model is reported in the frame's user units.
ReconstructResult reconstructPoints(const PointCloud& canonical, const CanonicalFrame& frame,
                                    const ReconstructRequest& request);

// Releases the engine context (the module calls it at interpreter exit, before Vulkan's
// own teardown). A later call creates a new one.
void releaseContext();

// Validation-layer errors seen by the engine's debug messenger so far (NVD_VALIDATION=1).
uint64_t validationErrors();

}  // namespace nvd::python
