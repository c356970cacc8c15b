#include "cad/write_evaluation_layout.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cad/ground_truth_json.h"
#include "cad/sample_curve.h"
#include "cad/sample_surface.h"
#include "core/error.h"
#include "io/ply.h"

namespace nvd::cad {
namespace {

io::PlyPoints toPly(const PrimitiveSamples& samples) {
  io::PlyPoints ply;
  ply.points.reserve(samples.size());
  for (const auto& p : samples.points) ply.points.push_back(p.cast<float>());
  ply.int_props["primitive_index"] = samples.primitive;
  return ply;
}

}  // namespace

void writeAdjacencyMatrix(const GroundTruth& gt, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot open for writing");
  out << "FE\n";
  for (size_t s = 0; s < gt.surfaces.size(); ++s) {
    out << s;
    for (int c : gt.surface_curves[s]) out << ' ' << c;
    out << '\n';
  }
  out << "EV\n";
  for (size_t c = 0; c < gt.curves.size(); ++c) {
    out << c;
    for (int v : gt.curve_corners[c]) out << ' ' << v;
    out << '\n';
  }
  if (!out) throw Error(path + ": write failed");
}

EvaluationLayoutSummary writeEvaluationLayout(const GroundTruth& gt, const std::string& dir, uint64_t seed,
                                              const std::string& source_path) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw Error(dir + ": cannot create output directory");

  io::PlyPoints vertices;
  std::vector<int> corner_index;
  for (size_t v = 0; v < gt.corners.size(); ++v) {
    vertices.points.push_back(gt.corners[v].position.cast<float>());
    corner_index.push_back(int(v));
  }
  vertices.int_props["primitive_index"] = corner_index;
  io::writePlyPoints(dir + "/vertices.ply", vertices);

  const PrimitiveSamples curves = sampleCurves(gt, 1000.0);
  io::writePlyPoints(dir + "/curves.ply", toPly(curves));
  const PrimitiveSamples surfaces = sampleSurfaces(gt, 10000.0, seed);
  io::writePlyPoints(dir + "/surfaces.ply", toPly(surfaces));
  writeAdjacencyMatrix(gt, dir + "/adj_matrix.txt");

  std::ofstream json(dir + "/gt.json");
  if (!json) throw Error(dir + "/gt.json: cannot open for writing");
  json << groundTruthToJson(gt, source_path).dump(1) << '\n';
  return {surfaces.size(), curves.size()};
}

}  // namespace nvd::cad
