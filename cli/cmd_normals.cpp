// nvd normals INPUT [-o out.ply] [--score]: the normals nvd estimates for a cloud without them
// and, for a noisy cloud, the points moved onto their surfaces (normals/prepare_cloud.h: what
// `nvd reconstruct` samples at the same --resolution), written as a PLY; --score compares the
// normals with those the file carries (e.g. `nvd gt`'s points.ply) and prints the angle errors.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "core/error.h"
#include "core/grid.h"
#include "io/canonical.h"
#include "io/ply.h"
#include "normals/prepare_cloud.h"
#include "normals/normal_accuracy.h"

namespace {

struct NormalsArguments {
  std::string input, output;
  bool score = false;
  bool no_denoise = false;
  int resolution = 256;
  double edge_voxels = 2;
};

void printScore(const nvd::PointCloud& cloud, const nvd::normals::PreparedCloud& prepared, const NormalsArguments& a) {
  const double edge_distance = a.edge_voxels * nvd::gridSpacing(a.resolution);
  const auto s = nvd::normals::normalAccuracy(cloud.points, prepared.cloud.normals, cloud.normals, edge_distance);
  std::printf("angle error (degrees): median %.2f, p95 %.2f; within %g voxels of an edge (%zu points): median %.2f, "
              "p95 %.2f; flipped %.4f\n",
              s.median_degrees, s.p95_degrees, a.edge_voxels, s.edge_points, s.edge_median_degrees,
              s.edge_p95_degrees, s.flipped_share);
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<NormalsArguments>();
  auto* cmd = app.add_subcommand("normals", "Estimate oriented normals of a point cloud (what reconstruct does for a bare cloud)");
  cmd->add_option("INPUT", args->input, "point cloud (.ply .xyz .pts)")->required();
  cmd->add_option("-o,--output", args->output, "output .ply with the estimated normals (user units)");
  cmd->add_flag("--no-denoise", args->no_denoise, "keep noisy points where they are (reconstruct moves them onto their surfaces)");
  cmd->add_flag("--score", args->score, "compare with the file's own normals: angle errors, also near edges");
  cmd->add_option("--resolution", args->resolution, "grid whose voxel sets the edge distance of --score and the noise that is denoised")
      ->capture_default_str()->check(CLI::Range(16, 1024));
  cmd->add_option("--edge-voxels", args->edge_voxels, "--score: points this close to an edge are scored apart")
      ->capture_default_str()->check(CLI::Range(0.5, 16.0));
  cmd->callback([args] {
    nvd::CanonicalFrame frame;
    const nvd::PointCloud cloud = nvd::io::loadPointCloudCanonical(args->input, &frame);
    if (args->score && !cloud.hasNormals())
      throw nvd::Error(args->input + ": --score needs a file with normals to compare with");
    nvd::normals::PrepareOptions prepare;
    prepare.denoise = !args->no_denoise;
    prepare.voxel = nvd::gridSpacing(args->resolution);
    nvd::PointCloud bare;
    bare.points = cloud.points;
    const nvd::normals::PreparedCloud prepared = nvd::normals::prepareCloud(std::move(bare), prepare);
    const nvd::normals::NormalEstimate& e = prepared.normal_estimate;
    std::fprintf(stderr, "nvd normals: %zu points, k = %d, %zu signs from the outside, %zu from a wall's other side, %zu from neighbours%s\n",
                 cloud.size(), e.neighbours, e.oriented_by_outside, e.oriented_by_wall, e.oriented_by_neighbours,
                 e.encloses_volume ? "" : "; the cloud encloses no volume: signs are only consistent");
    const nvd::normals::DenoiseReport& d = prepared.denoise;
    if (d.applied)
      std::fprintf(stderr, "nvd normals: noise %.3g voxels at R = %d: %zu points moved onto their surfaces (median %.3g voxels, k = %d), %.3g voxels left\n",
                   d.noise_before / prepare.voxel, args->resolution, d.moved, d.median_shift / prepare.voxel, d.neighbours,
                   d.noise_after / prepare.voxel);
    if (args->score) printScore(cloud, prepared, *args);
    if (args->output.empty()) return;
    nvd::io::PlyPoints out;
    for (const nvd::Vec3f& p : prepared.cloud.points) out.points.push_back(frame.toUser(p.cast<double>()).cast<float>());
    out.normals = prepared.cloud.normals;
    nvd::io::writePlyPoints(args->output, out);
  });
});

}  // namespace
