// `nvd gt CAD_FILE -o DIR`: ground truth of a B-Rep in the authors' evaluation layout, plus
// optional simulated scan (points.ply) and Voronoi labels (nearest.npy, labels.npy). The
// primitives are the faces on one surface and the edges on one curve merged
// (cad/merge_same_surfaces.h), or the file's own faces and edges with --keep-faces.
#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "cad/add_gaussian_noise.h"
#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "cad/read_shape.h"
#include "cad/voronoi_labels.h"
#include "cad/write_evaluation_layout.h"
#include "cli/command.h"
#include "core/error.h"
#include "io/npy.h"
#include "io/ply.h"

namespace {

struct GtOptions {
  std::string input;
  std::string output;
  size_t points = 0;
  double noise = 0.0;
  bool labels = false;
  bool keep_faces = false;
  int resolution = 256;
  uint64_t seed = 0;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string typeHistogram(const std::map<std::string, int>& counts) {
  std::string s;
  for (const auto& [name, n] : counts) s += (s.empty() ? "" : " ") + name + "=" + std::to_string(n);
  return s.empty() ? "none" : s;
}

void writePoints(const nvd::cad::GroundTruth& gt, const GtOptions& o) {
  nvd::cad::PoissonPoints poisson = nvd::cad::poissonDiskPoints(gt, o.points, o.seed);
  nvd::cad::addGaussianNoise(poisson.samples.points, o.noise, nvd::CanonicalFrame::kDiagonal, o.seed);
  nvd::io::PlyPoints ply;
  for (size_t i = 0; i < poisson.samples.size(); ++i) {
    ply.points.push_back(poisson.samples.points[i].cast<float>());
    ply.normals.push_back(poisson.samples.normals[i].cast<float>());
  }
  ply.int_props["surface_index"] = poisson.samples.primitive;
  nvd::io::writePlyPoints(o.output + "/points.ply", ply);
  std::printf("points.ply: %zu Poisson-disk points (min spacing %.5f), noise sigma %.4f x diagonal\n",
              ply.points.size(), poisson.min_spacing, o.noise);
}

void writeLabels(const nvd::cad::GroundTruth& gt, const GtOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const nvd::cad::VoronoiLabels labels = nvd::cad::computeVoronoiLabels(gt, o.resolution);
  const size_t r = size_t(o.resolution);
  nvd::io::writeNpy(o.output + "/nearest.npy", {r, r, r}, labels.nearest.data.data());
  nvd::io::writeNpy(o.output + "/labels.npy", {r, r, r}, labels.boundary.data.data());
  size_t flagged = 0;
  for (uint8_t b : labels.boundary.data) flagged += b;
  std::printf("nearest.npy, labels.npy: R=%d, %.1f%% boundary nodes, %.2f s\n", o.resolution,
              100.0 * double(flagged) / double(labels.boundary.data.size()), secondsSince(t0));
}

void runGt(const GtOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const TopoDS_Shape shape = nvd::cad::readShape(o.input);
  const nvd::cad::GroundTruth gt = nvd::cad::extractGroundTruth(
      shape, nullptr, o.keep_faces ? nvd::cad::GtPrimitives::PerFace : nvd::cad::GtPrimitives::PerPrimitive);
  std::map<std::string, int> surface_types, curve_types;
  for (const auto& s : gt.surfaces) ++surface_types[s.type == nvd::cad::SurfaceType::Other ? "other:" + s.kind : s.kind];
  for (const auto& c : gt.curves) ++curve_types[c.type == nvd::cad::CurveType::Other ? "other:" + c.kind : c.kind];
  std::printf("%s: %zu surfaces (%s), %zu curves (%s), %zu corners, FE %zu, EV %zu; skipped %d seam and %d degenerate edges\n",
              o.input.c_str(), gt.surfaces.size(), typeHistogram(surface_types).c_str(), gt.curves.size(),
              typeHistogram(curve_types).c_str(), gt.corners.size(), gt.feCount(), gt.evCount(), gt.seam_edges,
              gt.degenerate_edges);
  if (gt.primitives == nvd::cad::GtPrimitives::PerPrimitive)
    std::printf("merged: %zu surfaces from %zu faces, %zu curves from %zu edges (%d inside one surface dropped)\n",
                gt.surfaces.size(), gt.faceCount(), gt.curves.size(), gt.edgeCount() + size_t(gt.inner_edges),
                gt.inner_edges);
  const nvd::cad::EvaluationLayoutSummary summary = nvd::cad::writeEvaluationLayout(gt, o.output, o.seed, o.input);
  std::printf("%s: vertices.ply curves.ply (%zu samples) surfaces.ply (%zu samples) adj_matrix.txt gt.json, %.2f s\n",
              o.output.c_str(), summary.curve_samples, summary.surface_samples, secondsSince(t0));
  if (o.points > 0) writePoints(gt, o);
  if (o.labels) writeLabels(gt, o);
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto options = std::make_shared<GtOptions>();
  auto* cmd = app.add_subcommand("gt", "Ground truth of a B-Rep (STEP/IGES/BREP) in the evaluation layout");
  cmd->add_option("CAD_FILE", options->input, "input .step/.stp/.iges/.igs/.brep")->required();
  cmd->add_option("-o,--output", options->output, "output directory")->required();
  cmd->add_option("--points", options->points, "also write DIR/points.ply: this many Poisson-disk points with normals");
  cmd->add_option("--noise", options->noise, "Gaussian noise on points.ply, sigma as a fraction of the bbox diagonal")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--labels", options->labels, "also write DIR/nearest.npy (int32) and DIR/labels.npy (uint8), (R,R,R)");
  cmd->add_option("--resolution", options->resolution, "grid resolution R for --labels")->check(CLI::Range(2, 1024));
  cmd->add_option("--seed", options->seed, "random seed for sampling and noise");
  cmd->add_flag("--keep-faces", options->keep_faces,
                "one surface per B-Rep face and one curve per edge, as the file splits them (default: faces on "
                "one surface and edges on one curve merged into one primitive)");
  cmd->callback([options] {
    if (options->noise > 0.0 && options->points == 0) throw nvd::Error("--noise needs --points");
    runGt(*options);
  });
});

}  // namespace
