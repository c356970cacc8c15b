#pragma once
// The Split-and-Fit chain that `nvd reconstruct` (cli/cmd_reconstruct.cpp) and the Python
// module (python/pipeline.h) both run, in two halves so that a caller sharing one GPU
// context between threads can hold it for the first only:
//   computeCells  GPU: UDF (grid/udf_input.h or grid/udf.h), boundary (grid/boundary.h),
//                 cells (grid/cells.h);
//   fitAndSolid   CPU: fitting and topology (fit/reconstruct.h), the B-Rep (fit/brep/model_solid.h).
// Each stage's time goes into the run's info (model.json's "times") and to `progress`.
// Reading the input, choosing its frame, and writing or returning the result stay with the
// caller.
#include <functional>
#include <optional>
#include <string>

#include "core/frame.h"
#include "core/geometry.h"
#include "core/grid.h"
#include "fit/brep/build_solid.h"
#include "fit/reconstruct.h"
#include "fit/model/reconstruction.h"
#include "fit/output/write_reconstruction.h"
#include "grid/boundary.h"
#include "grid/cells.h"
#include "grid/device_limits.h"
#include "grid/udf_input.h"

namespace nvd::gpu {
class Context;
struct DeviceInfo;
}

namespace nvd::pipeline {

// `--boundary both`: the network's cells and the analytic rule's are both fitted, and the model
// whose surfaces fit their support more closely (fit::supportWeightedFitError) is kept. Neither
// boundary wins everywhere (the rule on occt-misc's mechanical parts, the network on many
// synthetic parts and the furniture models); on the 100 synthetic test parts and 16 occt-misc
// parts the pick beats each alone on average (bench/results/network.md).
constexpr const char* kBothBoundariesFlag = "both";
bool picksBetweenBoundaries(const std::string& flag);

// A mask's boundary: grid::boundaryOptionsFromFlag ("nvd", "analytic", or a .npy path), with the
// weight file of "nvd": `weights`, else the shipped ones (pipeline/shipped_weights.h), else it
// throws `missing_weights_message` (the caller names its own options); a weight file that cannot
// be read fails here, before the UDF is computed. "both" is refused: a mask alone has no fit to
// pick with (a reconstruction's flag goes through setReconstructionBoundary).
grid::BoundaryOptions boundaryFromFlag(const std::string& flag, const std::string& weights,
                                       const std::string& missing_weights_message);

// The UDF options when the boundary mask is all that is wanted (`nvd boundary`): the network's
// own features (below), else the cloud's normals.
grid::UdfOptions maskOnlyUdfOptions(const grid::BoundaryOptions& boundary);

// The boundary mask of an input. The network was trained on the UDF of bare clouds (PCA
// tangent disks, train/build_patches.h), so when `in`'s UDF used the cloud's own normals the
// network is given in.pca_udf, the same points' UDF with PCA normals: computed here (timed in
// *feature_seconds) unless loadOrComputeUdf made it beside the other (with_pca_udf, which
// costs far less). The cells are cut on the field the mask came from (cellField), so that the
// mask and the band it splits agree, and the fitting keeps the UDF with normals, which follows
// the surface better (bench/results/brep.md, 2026-12-21 evening).
BoundaryMask boundaryOf(gpu::Context& context, grid::UdfInput& in, const grid::BoundaryOptions& options,
                        double* feature_seconds = nullptr);
// The field boundaryOf's mask came from: in.pca_udf for the network when there is one, else in.udf.
const UdfGrid& cellField(const grid::UdfInput& in, const grid::BoundaryOptions& options);

// The default boundary of `nvd reconstruct` and the Python module: "both" (above) when this
// build has the network, a weight file is given or ships (findShippedWeights), and the network
// tiles the grid (`resolution` a multiple of 16 from 32; 0 = not known before the input is read,
// as for a .npy UDF grid); else "analytic". Neither boundary alone is the better default: the
// rule wins on real mechanical CAD, the network on the synthetic parts and the occt-misc
// furniture, and the pick beats both on held-out parts (bench/results/network.md, "Both
// boundaries"), for the network's ~14 s and a second fit at R = 256 on two cores.
std::string defaultBoundaryFlag(const std::string& weights, int resolution);

// What model.json calls the boundary source: "network", "analytic", or the .npy path.
std::string boundaryName(const grid::BoundaryOptions& boundary);

struct ReconstructionRequest {
  // The input file (anything grid/udf_input.h reads), or, with `points`, the name model.json
  // gives the points.
  std::string input;
  // Points already in the canonical frame `frame`, used instead of reading `input`.
  const PointCloud* points = nullptr;
  // With `points`: their frame (required). With a file: replaces its bounding-box frame when
  // set (ignored for a UDF grid .npy, which is already canonical).
  const CanonicalFrame* frame = nullptr;
  std::string frame_source = "bounding box";  // model.json's name for where `frame` came from
  int resolution = 256;
  bool denoise = true;             // a noisy cloud's points onto their surfaces (grid::UdfOptions::denoise)
  grid::BoundaryOptions boundary;  // setReconstructionBoundary
  // With the network boundary: also cut the analytic rule's cells on the fitting's field, fit
  // both, keep the better model (picksBetweenBoundaries).
  bool pick_against_analytic = false;
  fit::ReconstructOptions fit;     // its seed is model.json's seed too
  bool solid = true;               // build the B-Rep solid
  fit::CompletionOptions completion;  // surfaces for what the solid leaves unexplained (fit/complete_model.h)
  fit::LayoutSource layout = fit::LayoutSource::Cells;
};

// A reconstruction's --boundary flag, "both" included, into request.boundary and
// request.pick_against_analytic; the weights as boundaryFromFlag takes them.
void setReconstructionBoundary(ReconstructionRequest& request, const std::string& flag, const std::string& weights,
                               const std::string& missing_weights_message);

struct ReconstructionRun {
  grid::UdfInput input;  // the UDF grid, the canonical points, their frame and kind
  grid::CellsResult cells;  // of the kept boundary
  std::optional<grid::CellsResult> analytic_cells;  // pick_against_analytic, until fitAndSolid picks
  fit::Reconstruction model;
  std::optional<fit::SolidResult> solid;  // when the request asked for one
  fit::ReconstructionInfo info;           // model.json's input, frame, boundary, times, seed
};

// Called once per stage as it finishes: its name, seconds, and a line saying what it made.
using StageProgress = std::function<void(const char* stage, double seconds, const std::string& detail)>;
// Called as a stage starts (a live display's cue): "udf", "boundary", "cells", "fit" (fitting
// and topology, whose several stages are reported together when it ends), "solid".
using StageStarted = std::function<void(const char* stage)>;

// The GPU half: fills the run's input, cells and info.
ReconstructionRun computeCells(gpu::Context& context, const ReconstructionRequest& request,
                               const StageProgress& progress = {}, const StageStarted& started = {});

// The CPU half on computeCells' run: fills its model and, when requested, its solid.
void fitAndSolid(ReconstructionRun& run, const ReconstructionRequest& request, const StageProgress& progress = {},
                 const StageStarted& started = {});

}  // namespace nvd::pipeline
