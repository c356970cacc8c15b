#include "python/pipeline.h"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>

#include "core/error.h"
#include "engine/context.h"
#include "fit/output/write_reconstruction.h"
#include "fit/output/write_step.h"
#include "grid/boundary.h"
#include "grid/udf.h"
#include "io/canonical.h"
#include "grid/device_limits.h"
#include "pipeline/run_reconstruction.h"

namespace nvd::python {

namespace {

namespace fs = std::filesystem;

// One context for the module's lifetime: creating one (and compiling its pipelines) costs far
// more than a small grid, and the pipeline cache lives in it.
std::mutex context_mutex;
std::unique_ptr<gpu::Context> context;

gpu::Context& lockedContext() {
  if (!context) context = gpu::Context::create();
  return *context;
}

// The pipeline's weight check's message, in the module's spelling of its arguments.
std::string missingWeightsMessage(const std::string& source) {
  return "boundary \"" + source + "\": no shipped weights found; pass weights=FILE or use \"analytic\"";
}

// writeStep writes files only, so the bytes go through a private temporary folder.
std::string stepBytes(const fit::SolidResult& solid, const CanonicalFrame& frame) {
  std::string pattern = (fs::temp_directory_path() / "nvd-python-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw Error("reconstruct: cannot create a temporary folder for model.step");
  const fs::path dir = pattern;
  const fs::path path = dir / "model.step";
  std::string bytes;
  try {
    fit::writeStep(path.string(), solid.shape, frame);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot read back the STEP file just written");
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return bytes;
}

}  // namespace

void checkResolution(int resolution) { grid::checkResolution(resolution); }

PointCloud canonicalPoints(PointCloud points, const std::string& source, CanonicalFrame& frame) {
  frame = io::canonicalize(points, source);
  return points;
}

UdfGrid pointUdf(const PointCloud& canonical, int resolution) {
  checkResolution(resolution);
  std::lock_guard<std::mutex> lock(context_mutex);
  return grid::computePointUdf(lockedContext(), canonical, resolution);
}

BoundaryMask boundaryMask(const UdfGrid& udf, const std::string& source, const std::string& weights) {
  const grid::BoundaryOptions options = pipeline::boundaryFromFlag(source, weights, missingWeightsMessage(source));
  std::lock_guard<std::mutex> lock(context_mutex);
  return grid::computeBoundary(lockedContext(), udf, options);
}

ReconstructResult reconstructPoints(const PointCloud& canonical, const CanonicalFrame& frame,
                                    const ReconstructRequest& request) {
  checkResolution(request.resolution);
  pipeline::ReconstructionRequest run_request;
  run_request.input = "points";
  run_request.points = &canonical;
  run_request.frame = &frame;
  run_request.resolution = request.resolution;
  const std::string boundary_flag =
      request.boundary.empty() ? pipeline::defaultBoundaryFlag(request.weights, request.resolution) : request.boundary;
  pipeline::setReconstructionBoundary(run_request, boundary_flag, request.weights, missingWeightsMessage(boundary_flag));
  run_request.fit.seed = request.seed;
  run_request.solid = request.solid;

  // The GPU stages hold the context; fitting and the solid are CPU work and let other
  // threads use it meanwhile.
  pipeline::ReconstructionRun run;
  {
    std::lock_guard<std::mutex> lock(context_mutex);
    run = pipeline::computeCells(lockedContext(), run_request);
  }
  pipeline::fitAndSolid(run, run_request);

  ReconstructResult result;
  result.model = fit::reconstructionJson(run.model, run.info, run.solid ? &*run.solid : nullptr);
  if (run.solid) result.step = stepBytes(*run.solid, run.info.frame);
  return result;
}

void releaseContext() {
  std::lock_guard<std::mutex> lock(context_mutex);
  context.reset();
}

uint64_t validationErrors() { return gpu::validationErrorCount(); }

}  // namespace nvd::python
