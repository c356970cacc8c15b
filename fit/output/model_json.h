#pragma once
// model.json: the reconstruction as JSON, in user units (every primitive with type,
// parameters, trims, error and support, FF/FE/EV/FV, the boundary source, the stage times, and
// "finished": true, written last), and the summary a reader of a finished one gets back
// (`nvd batch` skips the inputs whose model.json is finished and reports their counts).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/frame.h"
#include "fit/brep/build_solid.h"
#include "fit/complete_model.h"
#include "fit/model/reconstruction.h"
#include "normals/denoise_points.h"
#include "normals/estimate_normals.h"
#include <nlohmann/json_fwd.hpp>

namespace nvd::fit {

// Where the evaluation layout comes from: the cells' trimmed primitives (Cells, the default:
// it scored better on the flange and on synthetic parts, because the arrangement splits
// faces, edges and vertices where the primitives do not), or the valid B-Rep solid (Brep; an
// error when there is none).
enum class LayoutSource { Cells, Brep };

struct ReconstructionInfo {
  std::string input;
  std::string input_kind;
  std::string boundary;          // "network", "analytic", or the .npy path
  std::string frame_source;      // "bounding box", or the file it came from
  std::string normals = "none";  // the points' normals: "given", "estimated" or "none"
  normals::NormalEstimate normal_estimate;  // when estimated
  normals::DenoiseReport denoise;           // whether the points were moved onto their surfaces
  CanonicalFrame frame;
  std::vector<StageTime> times;  // stages before fitting (udf, boundary, cells)
  uint64_t seed = 0;
  LayoutSource layout = LayoutSource::Cells;
  std::string device;               // the Vulkan device of the grid stages ("" when none ran)
  uint64_t device_memory_peak = 0;  // bytes: the most device memory those stages held at once
  // `--boundary both`: each boundary's model and its supportWeightedFitError; `boundary` names
  // the one kept.
  struct BoundaryCandidate {
    std::string boundary;
    double fit_error = 0;  // canonical units
    int surfaces = 0;
  };
  std::vector<BoundaryCandidate> boundary_candidates;
  CompletionReport completion;      // what the solid leaves unexplained, and the surfaces added for it
};

// The reconstruction as JSON, in user units; `solid` (may be null) adds the "brep" summary.
nlohmann::json reconstructionJson(const Reconstruction& r, const ReconstructionInfo& info,
                                  const SolidResult* solid = nullptr);

// What a finished model.json says of its result.
struct ModelSummary {
  std::string input;
  size_t surfaces = 0, curves = 0, vertices = 0;
  std::optional<bool> solid_valid;  // absent without a B-Rep (--no-solid)
  std::optional<double> volume;
};

// The summary of a model.json that reconstruct finished; nothing when it is missing,
// unreadable or unfinished.
std::optional<ModelSummary> readFinishedModel(const std::string& model_json);

}  // namespace nvd::fit
