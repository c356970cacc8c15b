#include "pipeline/run_reconstruction.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include <tbb/parallel_invoke.h>

#include "core/error.h"
#include "core/number_text.h"
#include "engine/context.h"
#include "fit/brep/model_solid.h"
#include "fit/support_fit_error.h"
#include "grid/udf.h"
#include "io/input_file.h"
#include "net/inference.h"
#include "net/weights.h"
#include "pipeline/shipped_weights.h"

namespace nvd::pipeline {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void report(const StageProgress& progress, const char* stage, double seconds, const std::string& detail) {
  if (progress) progress(stage, seconds, detail);
}

// A resolution past largestResolution is refused before any work, naming the limit.
void checkGridBinding(const gpu::Context& context, int resolution) {
  const uint64_t texels = context.info().max_texel_buffer_elements;
  const uint64_t range = context.info().max_storage_buffer_range;
  const uint64_t voxels = uint64_t(resolution) * resolution * resolution;
  const int largest = grid::largestResolution(context.info());
  if (resolution <= largest) return;
  const bool by_texels = texels <= range;
  throw Error("resolution " + std::to_string(resolution) + ": hole filling and the cells bind the whole " +
              std::to_string(resolution) + "^3 grid (" + std::to_string(voxels) + " voxels), over this device's " +
              (by_texels ? "maxTexelBufferElements (" + std::to_string(texels) + ")"
                         : std::to_string(range >> 20) + " MiB maxStorageBufferRange for the voxel mask") +
              "; use --resolution " + std::to_string(largest) + " or lower");
}

void announce(const StageStarted& started, const char* stage) {
  if (started) started(stage);
}

grid::UdfOptions udfOptionsOf(const ReconstructionRequest& request) {
  grid::UdfOptions options;
  options.denoise = request.denoise;
  return options;
}

// Points already in memory and canonical: only their UDF is computed (timed like
// loadOrComputeUdf, which also times reading the file).

grid::UdfInput pointsUdf(gpu::Context& context, const ReconstructionRequest& request, bool with_pca_udf) {
  if (!request.frame) throw Error(request.input + ": in-memory points need the canonical frame they are in");
  grid::UdfInput in;
  in.points = *request.points;
  const auto t0 = Clock::now();
  grid::computeCloudUdf(context, in, request.resolution, udfOptionsOf(request), with_pca_udf);
  in.seconds = since(t0);
  in.frame = *request.frame;
  in.kind = "point cloud";
  in.elements = in.points.size();
  return in;
}

// The network needs the bare cloud's field when the input's UDF used the cloud's normals.
bool networkWantsPcaUdf(const grid::UdfInput& in, const grid::BoundaryOptions& options) {
  return options.source == grid::BoundarySource::Network && in.input_normals;
}

}  // namespace

bool picksBetweenBoundaries(const std::string& flag) { return flag == kBothBoundariesFlag; }

std::string defaultBoundaryFlag(const std::string& weights, int resolution) {
  if (!grid::networkBoundaryAvailable() || !net::patchesTileResolution(resolution)) return "analytic";
  return !weights.empty() || !findShippedWeights().empty() ? kBothBoundariesFlag : "analytic";
}

grid::UdfOptions maskOnlyUdfOptions(const grid::BoundaryOptions& boundary) {
  grid::UdfOptions options;
  options.use_input_normals = boundary.source != grid::BoundarySource::Network;
  return options;
}

BoundaryMask boundaryOf(gpu::Context& context, grid::UdfInput& in, const grid::BoundaryOptions& options,
                        double* feature_seconds) {
  if (feature_seconds) *feature_seconds = 0;
  if (networkWantsPcaUdf(in, options) && in.pca_udf.data.empty()) {
    const auto t0 = Clock::now();
    in.pca_udf = grid::computePointUdf(context, in.points, in.udf.resolution, maskOnlyUdfOptions(options));
    if (feature_seconds) *feature_seconds = since(t0);
  }
  return grid::computeBoundary(context, cellField(in, options), options);
}

const UdfGrid& cellField(const grid::UdfInput& in, const grid::BoundaryOptions& options) {
  return networkWantsPcaUdf(in, options) && !in.pca_udf.data.empty() ? in.pca_udf : in.udf;
}

namespace {
grid::BoundaryOptions boundaryWithWeights(const std::string& flag, const std::string& weights,
                                          const std::string& missing_weights_message) {
  grid::BoundaryOptions options = grid::boundaryOptionsFromFlag(flag);
  if (options.source == grid::BoundarySource::Network) {
    options.path = weights.empty() ? findShippedWeights() : weights;
    if (options.path.empty()) throw Error(missing_weights_message);
    // A bad weight file should fail now, not after the UDF has been computed.
    (void)net::readUNetWeights(options.path);
  }
  return options;
}
}  // namespace

grid::BoundaryOptions boundaryFromFlag(const std::string& flag, const std::string& weights,
                                       const std::string& missing_weights_message) {
  if (picksBetweenBoundaries(flag))
    throw Error("boundary both: only a reconstruction fits two boundaries' cells and keeps one; a mask comes from "
                "nvd or analytic");
  return boundaryWithWeights(flag, weights, missing_weights_message);
}

void setReconstructionBoundary(ReconstructionRequest& request, const std::string& flag, const std::string& weights,
                               const std::string& missing_weights_message) {
  request.pick_against_analytic = picksBetweenBoundaries(flag);
  request.boundary = boundaryWithWeights(request.pick_against_analytic ? "nvd" : flag, weights, missing_weights_message);
}

std::string boundaryName(const grid::BoundaryOptions& boundary) {
  switch (boundary.source) {
    case grid::BoundarySource::Network: return "network";
    case grid::BoundarySource::Analytic: return "analytic";
    case grid::BoundarySource::File: break;
  }
  return boundary.path;
}

namespace {

ReconstructionRun cellsOfRequest(gpu::Context& context, const ReconstructionRequest& request,
                                 const StageProgress& progress, const StageStarted& started) {
  ReconstructionRun run;
  fit::ReconstructionInfo& info = run.info;
  info.input = request.input;
  info.seed = request.fit.seed;
  info.layout = request.layout;
  info.frame_source = request.frame_source;
  info.boundary = boundaryName(request.boundary);
  context.resetDeviceMemoryPeak();

  // A .npy grid brings its own resolution, checked once it is read.
  const bool resolution_known = request.points || io::fileExtension(request.input) != ".npy";
  if (resolution_known) checkGridBinding(context, request.resolution);
  // The network's patches tile the grid at stride 16 (net/inference.h): refuse other sizes now,
  // not after the UDF.
  if (resolution_known && request.boundary.source == grid::BoundarySource::Network &&
      !net::patchesTileResolution(request.resolution))
    throw Error("resolution " + std::to_string(request.resolution) +
                ": the network boundary needs a multiple of 16 from 32 (e.g. " +
                std::to_string(std::max(32, request.resolution / 16 * 16)) + " or " +
                std::to_string(std::max(32, (request.resolution + 15) / 16 * 16)) + "), or use --boundary analytic");
  announce(started, "udf");
  // The network's own field comes from the same pass (boundaryOf).
  const bool network = request.boundary.source == grid::BoundarySource::Network;
  run.input = request.points ? pointsUdf(context, request, network)
                             : grid::loadOrComputeUdf(context, request.input, request.resolution, udfOptionsOf(request),
                                                      request.frame, network);
  grid::UdfInput& in = run.input;
  checkGridBinding(context, in.udf.resolution);
  info.frame = in.frame;
  info.input_kind = in.kind;
  info.normals = in.normals;
  info.normal_estimate = in.normal_estimate;
  info.denoise = in.denoise;
  info.times.push_back({"udf", in.seconds});
  report(progress, "udf", in.seconds,
         in.kind + (in.elements ? ", " + std::to_string(in.elements) + " elements" : std::string()) + ", " +
             std::to_string(in.udf.resolution) + "^3" +
             (in.normals == "estimated" ? ", normals estimated (k = " + std::to_string(in.normal_estimate.neighbours) +
                                              (in.normal_estimate.encloses_volume ? "" : ", an open sheet: signs only consistent") + ")"
                                        : std::string()) +
             (in.denoise.applied ? ", noise " + numberText(std::round(in.denoise.noise_before / gridSpacing(in.udf.resolution) * 100) / 100) +
                                       " voxels: points denoised" : std::string()) +
             (in.pca_udf.data.empty() ? "" : ", with the bare-cloud UDF for the network") +
             ", frame: " + info.frame_source);

  announce(started, "boundary");
  auto t0 = Clock::now();
  double feature_seconds = 0;
  const BoundaryMask mask = boundaryOf(context, in, request.boundary, &feature_seconds);
  info.times.push_back({"boundary", since(t0)});
  report(progress, "boundary", since(t0),
         info.boundary + (feature_seconds > 0 ? ", of it " + numberText(std::round(feature_seconds * 100) / 100) + " s the bare-cloud UDF" : ""));

  announce(started, "cells");
  t0 = Clock::now();
  run.cells = grid::extractCells(context, cellField(in, request.boundary), mask);
  if (request.pick_against_analytic) {
    if (request.boundary.source != grid::BoundarySource::Network)
      throw Error("boundary: picking against the analytic rule needs the network boundary");
    // The rule reads the field the fitting uses, as an analytic-only run does.
    grid::BoundaryOptions rule;
    rule.source = grid::BoundarySource::Analytic;
    run.analytic_cells = grid::extractCells(context, in.udf, grid::computeBoundary(context, in.udf, rule));
  }
  info.device = context.info().name;
  info.device_memory_peak = context.deviceMemoryPeak();
  // The GPU half is done: the memory blocks its stages handed on to each other go back now,
  // not after the fitting (gpu::Context::keepMemoryBlock).
  context.releaseKeptMemory();
  info.times.push_back({"cells", since(t0)});
  report(progress, "cells", since(t0),
         std::to_string(run.cells.graph.cell_voxels.size()) + " cells" +
             (run.analytic_cells ? ", the analytic rule's " + std::to_string(run.analytic_cells->graph.cell_voxels.size())
                                 : std::string()));
  return run;
}

}  // namespace

ReconstructionRun computeCells(gpu::Context& context, const ReconstructionRequest& request,
                               const StageProgress& progress, const StageStarted& started) {
  try {
    return cellsOfRequest(context, request, progress, started);
  } catch (const Error& e) {
    // The network needs the most device memory of the boundaries (the bare cloud's UDF beside
    // the fitting's, and its activations): where it is the default, a user may not know it ran.
    const std::string what = e.what();
    if (request.boundary.source == grid::BoundarySource::Network && what.rfind("device memory:", 0) == 0)
      throw Error(what + ", or --boundary analytic (no network: less device memory)");
    throw;
  }
}

void fitAndSolid(ReconstructionRun& run, const ReconstructionRequest& request, const StageProgress& progress,
                 const StageStarted& started) {
  announce(started, "fit");
  const fit::ReconstructOptions fit_options = fit::forDenoisedPoints(request.fit, run.input.denoise);
  if (!run.analytic_cells) {
    run.model = fit::reconstruct(run.input.udf, run.cells.labels, run.input.points, fit_options);
  } else {
    // The two fits run side by side: each has long serial stretches the other fills.
    const auto t0 = Clock::now();
    fit::Reconstruction rival;
    tbb::parallel_invoke(
        [&] { run.model = fit::reconstruct(run.input.udf, run.cells.labels, run.input.points, fit_options); },
        [&] { rival = fit::reconstruct(run.input.udf, run.analytic_cells->labels, run.input.points, fit_options); });
    const double fit_seconds = since(t0);
    const double network_error = fit::supportWeightedFitError(run.model);
    const double analytic_error = fit::supportWeightedFitError(rival);
    fit::ReconstructionInfo& info = run.info;
    info.boundary_candidates = {{"network", network_error, int(run.model.surfaces.size())},
                                {"analytic", analytic_error, int(rival.surfaces.size())}};
    // A tie (two models without a supported surface, too) keeps the rule's, the old default.
    if (analytic_error <= network_error) {
      info.boundary = "analytic";
      std::swap(run.model, rival);
      std::swap(run.cells, *run.analytic_cells);
    }
    run.analytic_cells.reset();
    // Both fits' wall time; the kept model's own stages below ran inside it.
    info.times.push_back({"fit both", fit_seconds});
    report(progress, "fit both", fit_seconds,
           "kept " + info.boundary + " (support fit error: network " +
               numberText(info.frame.lengthToUser(network_error)) + ", analytic " +
               numberText(info.frame.lengthToUser(analytic_error)) + ")");
  }
  for (const auto& t : run.model.times) report(progress, t.stage.c_str(), t.seconds, "");
  if (!request.solid) return;
  announce(started, "solid");
  const fit::SolidResult first = fit::buildModelSolid(run.model, run.input.udf, run.input.points);
  report(progress, "solid", first.seconds, first.valid ? fit::solidSummary(first) : "no valid solid: " + first.status);
  announce(started, "completion");
  fit::Completion completed = fit::completeModel(std::move(run.model), first, run.input.udf, run.input.points,
                                                 fit_options, run.info.frame, request.completion);
  run.info.completion = std::move(completed.report);
  run.solid = std::move(completed.solid);
  run.model = fit::withSolidSurfaces(std::move(completed.model), *run.solid);
  const fit::CompletionReport& c = run.info.completion;
  run.info.times.push_back({"completion", c.seconds});
  report(progress, "completion", c.seconds,
         (c.added_surfaces > 0 ? std::to_string(c.added_surfaces) + " surfaces added: " +
                                     (run.solid->valid ? fit::solidSummary(*run.solid) : "no valid solid")
                               : std::string("nothing added")) +
             (c.unexplained.empty() ? "" : "; features missing: " + fit::unexplainedSummary(c.unexplained, run.info.frame)));
}

}  // namespace nvd::pipeline
