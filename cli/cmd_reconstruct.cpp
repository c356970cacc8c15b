// nvd reconstruct INPUT -o OUTDIR: the whole Split-and-Fit pipeline (pipeline/run_reconstruction.h)
// on a point cloud, mesh or (R,R,R,4) UDF grid: UDF, boundary, cells, fitting and topology;
// writes the evaluation layout, model.json and segmentation.ply (fit/output/write_reconstruction.h)
// in the user's units.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/command.h"
#include "cli/progress_display.h"
#include "core/error.h"
#include "engine/context.h"
#include "fit/output/write_reconstruction.h"
#include "grid/boundary.h"
#include "grid/device_limits.h"
#include "io/canonical.h"
#include "io/input_file.h"
#include "io/grid_npy.h"
#include "io/npy.h"
#include "pipeline/run_reconstruction.h"
#ifdef NVD_CLI_HAVE_RENDER
#include "render/render.h"
#endif

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct ReconstructArguments {
  std::string input, output, boundary, weights, frame, layout = "cells";
  int resolution = 256;
  bool resolution_given = false;
  bool quiet = false, json = false, no_residue = false, no_denoise = false, no_input_points = false, no_solid = false,
       no_completion = false;
  bool no_preview = false;
  bool tta = false;
  uint64_t seed = 0;
};

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The frame the grid uses: --frame, else the gt.json that `nvd gt` wrote beside points.ply
// (its labels.npy is in that frame), else the input's bounding box.
std::string chooseFrame(const ReconstructArguments& a, nvd::CanonicalFrame& frame, bool& given) {
  given = false;
  if (!a.frame.empty()) {
    frame = nvd::io::readFrameJson(a.frame);
    given = true;
    return a.frame;
  }
  const fs::path gt = fs::path(a.input).parent_path() / "gt.json";
  if (fs::path(a.input).filename() == "points.ply" && fs::exists(gt)) {
    try {
      frame = nvd::io::readFrameJson(gt.string());
      given = true;
      return gt.string();
    } catch (const nvd::Error&) {
      // An older gt.json without a grid frame: use the bounding box.
    }
  }
  return "bounding box";
}

std::string summary(const nvd::fit::Reconstruction& r) {
  std::map<std::string, int> st, ct;
  for (const auto& s : r.surfaces) ++st[nvd::surfaceTypeName(s.surface.type)];
  for (const auto& c : r.curves) ++ct[nvd::curveTypeName(c.curve.type)];
  auto list = [](const std::map<std::string, int>& m) {
    std::string s;
    for (const auto& [k, n] : m) s += (s.empty() ? "" : " ") + k + "=" + std::to_string(n);
    return s.empty() ? std::string("none") : s;
  };
  size_t fe = 0, ev = 0;
  for (const auto& c : r.curves) fe += c.surfaces.size(), ev += c.vertices.size();
  return std::to_string(r.surfaces.size()) + " surfaces (" + list(st) + "), " + std::to_string(r.curves.size()) +
         " curves (" + list(ct) + "), " + std::to_string(r.vertices.size()) + " vertices, FE " + std::to_string(fe) +
         ", EV " + std::to_string(ev);
}

void run(const ReconstructArguments& a) {
  // One line per finished stage on stderr; on a terminal also the running stage's live line
  // (cli/progress_display.h), its elapsed seconds under the finished lines' seconds column.
  nvd::cli::LiveLine live(nvd::cli::liveLineWanted(a.quiet));
  auto stageLabel = [](const char* stage) {
    char label[64];
    std::snprintf(label, sizeof label, "nvd reconstruct: %-15s", stage);
    return std::string(label);
  };
  auto started = [&](const char* stage) { live.begin(stageLabel(stage)); };
  auto progress = [&](const char* stage, double seconds, const std::string& detail) {
    live.end();
    if (a.quiet) return;
    char seconds_text[32];
    std::snprintf(seconds_text, sizeof seconds_text, " %6.2f s  ", seconds);
    live.print(stageLabel(stage) + seconds_text + detail);
  };
  nvd::pipeline::ReconstructionRequest request;
  request.input = a.input;
  // Boundary source: pipeline::defaultBoundaryFlag unless --boundary names one; a .npy names a
  // ground-truth mask or labels.
  std::string boundary_flag = a.boundary;
  // A .npy UDF grid brings its own resolution, not known yet: the default is then the rule.
  if (boundary_flag.empty())
    boundary_flag = nvd::pipeline::defaultBoundaryFlag(
        a.weights, nvd::io::fileExtension(a.input) == ".npy" ? 0 : a.resolution);
  nvd::pipeline::setReconstructionBoundary(
      request, boundary_flag, a.weights,
      "--boundary " + boundary_flag + ": no shipped weights found; pass --weights FILE or use --boundary analytic");
  request.resolution = a.resolution;
  if (request.boundary.source == nvd::grid::BoundarySource::File && !a.resolution_given &&
      nvd::io::fileExtension(a.input) != ".npy") {
    const nvd::io::NpyArray mask = nvd::io::readNpy(request.boundary.path);
    if (mask.shape.size() != 3) throw nvd::Error(request.boundary.path + ": a boundary grid must have shape (R,R,R)");
    request.resolution = int(mask.shape[0]);
  }
  bool frame_given = false;
  nvd::CanonicalFrame frame;
  request.frame_source = chooseFrame(a, frame, frame_given);
  request.frame = frame_given ? &frame : nullptr;
  request.fit.seed = a.seed;
  request.fit.residue_ransac = !a.no_residue;
  request.denoise = !a.no_denoise;
  request.completion.complete = !a.no_completion;
  request.fit.use_input_points = !a.no_input_points;
  request.solid = !a.no_solid;
  request.boundary.flip_tta = a.tta;
  request.layout = a.layout == "brep" ? nvd::fit::LayoutSource::Brep : nvd::fit::LayoutSource::Cells;

  auto context = nvd::gpu::Context::create();
  nvd::pipeline::ReconstructionRun run = nvd::pipeline::computeCells(*context, request, progress, started);
  nvd::pipeline::fitAndSolid(run, request, progress, started);
  const nvd::fit::Reconstruction& r = run.model;
  const nvd::grid::UdfInput& in = run.input;
  const nvd::fit::ReconstructionInfo& info = run.info;
  const std::optional<nvd::fit::SolidResult>& solid = run.solid;

  // preview.png (the solid, else its faces, else the fitted surfaces' samples) and input.png
  // (the cloud), one camera, written inside the output folder before it is moved into place.
  std::function<void(const std::string&)> write_previews;
  double preview_seconds = 0;
#ifdef NVD_CLI_HAVE_RENDER
  if (!a.no_preview)
    write_previews = [&](const std::string& tmp_dir) {
      started("preview");
      const bool have_shape = solid && !solid->shape.IsNull();
      nvd::PointCloud samples;
      if (!have_shape)  // the identity frame keeps the samples canonical, like the shape and the input
        for (const auto& group : nvd::fit::reconstructionLayout(r, in.udf, nvd::CanonicalFrame{}, a.seed).surfaces)
          samples.points.insert(samples.points.end(), group.begin(), group.end());
      nvd::render::PreviewResult shown;
      try {
        shown = nvd::render::writePreviewPictures(*context, tmp_dir, have_shape ? solid->shape : TopoDS_Shape(),
                                                  solid && solid->valid, samples, in.points, 512);
      } catch (const nvd::Error& e) {
        // The pictures are a convenience: a failure to draw them must not lose the result.
        progress("preview", 0.0, std::string("skipped: ") + e.what());
        return;
      }
      std::string detail = shown.wrote_preview ? "preview.png (" + shown.model_source + ")" : "no preview.png (nothing fitted)";
      if (shown.wrote_input) detail += ", input.png";
      preview_seconds = shown.seconds;
      progress("preview", shown.seconds, detail);
    };
#endif
  started("write");
  const auto t0 = Clock::now();
  nvd::fit::writeReconstruction(a.output, r, in.udf, in.points, info, solid ? &*solid : nullptr, write_previews);
  progress("write", since(t0) - preview_seconds, a.output);
  // Developers' view of the cells (64 MB at 256^3), beside fit's owner.npy.
  if (const char* debug = std::getenv("NVD_WRITE_OWNER_GRID"); debug && std::string(debug) == "1")
    nvd::io::writeGridNpy(a.output + "/cells.npy", run.cells.labels);

  if (a.json) {
    nlohmann::json j = nvd::fit::reconstructionJson(r, info, solid ? &*solid : nullptr);
    nlohmann::json brief{{"output", a.output}, {"boundary", j["boundary"]}, {"counts", j["counts"]}, {"times", j["times"]}};
    if (j.contains("brep")) brief["brep"] = j["brep"];
    std::printf("%s\n", brief.dump().c_str());
  } else {
    std::string brep = "no B-Rep (--no-solid)";
    if (solid)
      brep = solid->valid ? "model.step: " + nvd::fit::solidSummary(*solid)
                          : "model.step: NOT a valid solid (" + solid->status + ")";
    if (solid && solid->valid && !info.completion.unexplained.empty())
      brep += "; features missing: " + nvd::fit::unexplainedSummary(info.completion.unexplained, info.frame);
    // With both boundaries fitted, say which model was kept and over which.
    std::string boundary = info.boundary;
    for (const auto& c : info.boundary_candidates)
      if (c.boundary != info.boundary) boundary += " (its model fits closer than the " + c.boundary + "'s)";
    std::printf("%s: %s; boundary: %s; %s\n", a.output.c_str(), summary(r).c_str(), boundary.c_str(), brep.c_str());
  }
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<ReconstructArguments>();
  auto* cmd = app.add_subcommand("reconstruct", "Point cloud / mesh / UDF grid to fitted primitives and their topology");
  cmd->add_option("INPUT", args->input, "point cloud or mesh (any format `nvd info` reads), or a (R,R,R,4) UDF .npy")
      ->required();
  cmd->add_option("-o,--output", args->output, "output folder (replaced only once the new result is complete)")->required();
  cmd->add_option("--boundary", args->boundary,
                  "nvd (the network: the shipped weights, or --weights FILE), analytic, both (each boundary's cells fitted, the model whose surfaces fit their points more closely kept), or a ground-truth (R,R,R) .npy; default: both when weights ship or are given and R is a multiple of 16, else analytic");
  cmd->add_option("--weights", args->weights, "NVD-Net weight file for --boundary nvd (default: the shipped weights/nvdnet.nvdw, or NVD_WEIGHTS)");
  auto* res = cmd->add_option("--resolution", args->resolution,
                              "grid nodes per axis (default 256, or the --boundary .npy's; ignored for a .npy INPUT)")
                  ->check(CLI::Range(nvd::grid::kMinResolution, nvd::grid::kMaxResolution));
  cmd->add_option("--frame", args->frame,
                  "JSON with the frame {center, scale} (or gt.json's grid_frame); default: gt.json beside points.ply, "
                  "else the input's bounding box");
  cmd->add_option("--seed", args->seed, "seed of the RANSAC and sampling steps")->capture_default_str();
  cmd->add_flag("--no-denoise", args->no_denoise,
                "keep a noisy cloud's points where they are (by default they are moved onto their local surfaces before the UDF)");
  cmd->add_flag("--no-completion", args->no_completion,
                "do not add surfaces where the solid leaves input points unexplained (they are still found and reported)");
  cmd->add_flag("--no-residue", args->no_residue, "skip the RANSAC pass over band voxels no surface explains");
  cmd->add_flag("--no-input-points", args->no_input_points, "fit on the projected grid nodes only, not on the input points too");
  cmd->add_option("--layout", args->layout,
                  "evaluation layout from: cells (the fitted primitives trimmed to their support), or brep (the "
                  "valid solid's faces, edges and vertices)")
      ->check(CLI::IsMember({"cells", "brep"}))
      ->capture_default_str();
  cmd->add_flag("--tta", args->tta, "network boundary: the authors' 4-pass flip test-time augmentation (4x slower, not better in our measurements)");
  cmd->add_flag("--no-solid", args->no_solid, "skip the B-Rep solid (model.step, model_mesh.ply)");
#ifdef NVD_CLI_HAVE_RENDER
  cmd->add_flag("--no-preview", args->no_preview, "skip preview.png (the model) and input.png (the cloud), 512x512 iso");
#endif
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->add_flag("--json", args->json, "print the summary as one JSON line");
  cmd->callback([args, res] {
    args->resolution_given = res->count() > 0;
    run(*args);
  });
});

}  // namespace
