// nvd-ransac: the CGAL Efficient RANSAC baseline of the paper's comparison tables.
//   nvd-ransac INPUT.ply -o DIR --params default|tuned [--seed N] [--estimate-normals]
// Reads points (normals used when present), detects shapes in the canonical frame, and
// writes DIR/{vertices,curves,surfaces}.ply, DIR/adj_matrix.txt and DIR/shapes.json in the
// input's frame. GPL-3 (CGAL Shape_detection): built only into this bench executable.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <new>
#include <string>

#include "bench/ransac/detect_shapes.h"
#include "bench/ransac/write_ransac_output.h"
#include "core/error.h"
#include "core/frame.h"
#include "io/ply.h"

namespace {

struct Arguments {
  std::string input;
  std::string output_dir;
  std::string params = "default";
  uint32_t seed = 1;
  bool estimate_normals = false;
  bool quiet = false;
};

void run(const Arguments& args) {
  const nvd::ransac::RansacSettings settings = nvd::ransac::ransacSettingsByName(args.params);
  const nvd::io::PlyPoints ply = nvd::io::readPlyPoints(args.input);
  if (ply.points.empty()) throw nvd::Error(args.input + ": no points");
  for (const nvd::Vec3f& p : ply.points)
    if (!p.allFinite()) throw nvd::Error(args.input + ": non-finite point coordinates");

  nvd::CanonicalFrame frame;
  try {
    frame = nvd::CanonicalFrame::fromPoints(ply.points);
  } catch (const nvd::Error& e) {
    throw nvd::Error(args.input + ": " + e.what());
  }
  std::vector<nvd::Vec3d> canonical_points, normals;
  for (const nvd::Vec3f& p : ply.points) canonical_points.push_back(frame.toCanonical(p.cast<double>()));
  if (!args.estimate_normals)
    for (const nvd::Vec3f& n : ply.normals) normals.push_back(n.cast<double>());

  const nvd::ransac::RansacResult result =
      nvd::ransac::detectShapes(canonical_points, normals, settings, args.seed, args.input);
  std::vector<nvd::Vec3d> user_points;  // in CGAL's order, which the shapes' indices refer to
  for (const nvd::Vec3d& p : result.points) user_points.push_back(frame.toUser(p));
  std::vector<nvd::ransac::RansacShape> user_shapes;
  for (const auto& shape : result.shapes) user_shapes.push_back(nvd::ransac::shapeToUser(shape, frame));

  nvd::ransac::RunDescription description{args.input, args.params, args.seed, ply.points.size()};
  nvd::ransac::writeRansacOutput(args.output_dir, description, result, user_shapes, user_points, frame);

  if (!args.quiet) {
    std::map<std::string, int> counts;
    for (const auto& s : result.shapes) ++counts[nvd::ransac::shapeTypeName(s.type)];
    std::string summary;
    for (const auto& [name, n] : counts) summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + name;
    std::printf("nvd-ransac: %s: %zu shapes (%s), %zu of %zu points unassigned, normals %s, %.2f s\n",
                args.input.c_str(), result.shapes.size(), summary.empty() ? "none" : summary.c_str(),
                result.unassigned, ply.points.size(), result.normals_estimated ? "estimated" : "from input",
                result.normal_seconds + result.detect_seconds);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nvd-ransac: CGAL Efficient RANSAC baseline, written in the evaluation layout"};
  Arguments args;
  app.add_option("INPUT", args.input, "point cloud .ply (normals used when present)")->required();
  app.add_option("-o,--output", args.output_dir, "output folder (evaluation layout + shapes.json)")->required();
  app.add_option("--params", args.params, "parameter set: default (CGAL's) or tuned (the paper's)")
      ->check(CLI::IsMember({"default", "tuned"}));
  app.add_option("--seed", args.seed, "seed of CGAL::get_default_random() (repeatable runs)");
  app.add_flag("--estimate-normals", args.estimate_normals, "ignore input normals, estimate them (jet, k=18)");
  app.add_flag("-q,--quiet", args.quiet, "no summary line");
  try {
    app.parse(argc, argv);
    run(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const nvd::Error& e) {
    std::fprintf(stderr, "nvd-ransac: error: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "nvd-ransac: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nvd-ransac: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
