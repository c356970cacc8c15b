// nvd boundary INPUT --boundary nvd|analytic|FILE.npy -o mask.npy: a (R,R,R) uint8 boundary mask.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "engine/context.h"
#include "grid/boundary.h"
#include "grid/udf_input.h"
#include "io/grid_npy.h"
#include "pipeline/run_reconstruction.h"

namespace {

struct BoundaryArguments {
  std::string input, output, source = "analytic", weights;
  bool tta = false;
  int resolution = 256;
  float max_turn_degrees = 5.f;
};

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<BoundaryArguments>();
  auto* cmd = app.add_subcommand("boundary", "Voronoi boundary mask (R,R,R) uint8 from NVD-Net, the analytic UDF rule or a file");
  cmd->add_option("INPUT", args->input, "point cloud, mesh, or (R,R,R,4) UDF .npy from `nvd udf`")->required();
  cmd->add_option("--boundary", args->source, "nvd (the network: the shipped weights, or --weights FILE), analytic, or a ground-truth .npy")
      ->capture_default_str();
  cmd->add_option("--weights", args->weights, "NVD-Net weight file for --boundary nvd (default: the shipped weights/nvdnet.nvdw, or NVD_WEIGHTS)");
  cmd->add_flag("--tta", args->tta, "network boundary: the authors' 4-pass flip test-time augmentation (4x slower, not better in our measurements)");
  cmd->add_option("-o,--output", args->output, "output .npy, uint8 (R,R,R), 1 = boundary")->required();
  cmd->add_option("--resolution", args->resolution, "grid nodes per axis (ignored for a .npy INPUT)")
      ->capture_default_str()
      ->check(CLI::Range(2, 1024));
  cmd->add_option("--max-turn", args->max_turn_degrees, "analytic: degrees of turn of g per voxel that mark a boundary")
      ->capture_default_str();
  cmd->callback([args] {
    auto context = nvd::gpu::Context::create();
    nvd::grid::BoundaryOptions options = nvd::pipeline::boundaryFromFlag(
        args->source, args->weights, "--boundary nvd: no shipped weights found; pass --weights FILE or use --boundary analytic");
    options.flip_tta = args->tta;
    options.max_turn_degrees = args->max_turn_degrees;
    auto in = nvd::grid::loadOrComputeUdf(*context, args->input, args->resolution,
                                          nvd::pipeline::maskOnlyUdfOptions(options));
    const nvd::BoundaryMask mask = nvd::pipeline::boundaryOf(*context, in, options);
    nvd::io::writeGridNpy(args->output, mask);
    size_t ones = 0;
    for (uint8_t m : mask.data) ones += m != 0;
    std::fprintf(stderr, "nvd boundary: %s, %d^3, %zu boundary voxels\n", args->source.c_str(), mask.resolution, ones);
  });
});

}  // namespace
