// nvd udf INPUT -o grid.npy: the (R,R,R,4) float32 [d, gx, gy, gz] grid in the canonical frame.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "engine/context.h"
#include "grid/udf_input.h"
#include "io/grid_npy.h"

namespace {

struct UdfArguments {
  std::string input, output;
  int resolution = 256;
  bool raw = false;
  bool ignore_normals = false;
  int neighbours = 10;
};

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<UdfArguments>();
  auto* cmd = app.add_subcommand("udf", "Unsigned distance + direction field (R,R,R,4) of a point cloud or mesh (GPU)");
  cmd->add_option("INPUT", args->input, "point cloud (.ply .xyz .pts) or mesh (.ply .obj .stl .off)")->required();
  cmd->add_option("-o,--output", args->output, "output .npy, float32 (R,R,R,4): d, gx, gy, gz")->required();
  cmd->add_option("--resolution", args->resolution, "grid nodes per axis")->capture_default_str()->check(CLI::Range(2, 1024));
  cmd->add_flag("--raw", args->raw, "raw nearest-point distance instead of the tangent-disk surface (points only)");
  cmd->add_flag("--ignore-normals", args->ignore_normals, "estimate normals by kNN PCA even if the file has normals");
  cmd->add_option("--knn", args->neighbours, "neighbours for PCA normals and disk radii")->capture_default_str()->check(CLI::Range(3, 32));
  cmd->callback([args] {
    auto context = nvd::gpu::Context::create();
    nvd::grid::UdfOptions options;
    options.surface_aware = !args->raw;
    options.use_input_normals = !args->ignore_normals;
    options.neighbours = args->neighbours;
    const auto in = nvd::grid::loadOrComputeUdf(*context, args->input, args->resolution, options);
    nvd::io::writeGridNpy(args->output, in.udf);
    std::fprintf(stderr, "nvd udf: %s with %zu elements -> %d^3 grid in %.2f s on %s\n", in.kind.c_str(), in.elements,
                 in.udf.resolution, in.seconds, context->info().name.c_str());
  });
});

}  // namespace
