// nvd cells INPUT [--boundary nvd|analytic|FILE.npy] -o DIR: DIR/labels.npy (int32 (R,R,R),
// -1 = no cell), DIR/boundary.npy (the mask after band/border marking and hole filling),
// DIR/graph.json (cells, dropped tiny cells, contact counts).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/command.h"
#include "core/error.h"
#include "engine/context.h"
#include "grid/boundary.h"
#include "grid/cell_graph_json.h"
#include "grid/cells.h"
#include "grid/udf_input.h"
#include "io/canonical.h"
#include "io/grid_npy.h"
#include "pipeline/run_reconstruction.h"
#include "io/output_file.h"

namespace {

struct CellsArguments {
  std::string input, output, source = "analytic", weights, frame;
  bool tta = false;
  int resolution = 256;
  bool no_fill = false;
  int min_cell_voxels = 10;
  int max_growth = 3;
};

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<CellsArguments>();
  auto* cmd = app.add_subcommand("cells", "Cells (26-connected non-boundary band voxels) and their contact graph");
  cmd->add_option("INPUT", args->input, "point cloud, mesh, or (R,R,R,4) UDF .npy from `nvd udf`")->required();
  cmd->add_option("--boundary", args->source, "nvd (the network: the shipped weights, or --weights FILE), analytic, or a (R,R,R) .npy")
      ->capture_default_str();
  cmd->add_option("--weights", args->weights, "NVD-Net weight file for --boundary nvd (default: the shipped weights/nvdnet.nvdw, or NVD_WEIGHTS)");
  cmd->add_option("--frame", args->frame,
                  "canonical frame JSON (e.g. a gt.json from `nvd gt`) instead of the input's bounding box, so the "
                  "cells share a ground truth's grid");
  cmd->add_flag("--tta", args->tta, "network boundary: the authors' 4-pass flip test-time augmentation (4x slower, not better in our measurements)");
  cmd->add_option("-o,--output", args->output, "output folder")->required();
  cmd->add_option("--resolution", args->resolution, "grid nodes per axis (ignored for a .npy INPUT)")
      ->capture_default_str()
      ->check(CLI::Range(8, 1024));
  cmd->add_flag("--no-fill-holes", args->no_fill, "skip hole filling along the direction field");
  cmd->add_option("--min-cell-voxels", args->min_cell_voxels, "smaller cells are dropped")->capture_default_str();
  cmd->add_option("--max-growth", args->max_growth, "growth layers into the boundary for contacts")->capture_default_str();
  cmd->callback([args] {
    auto context = nvd::gpu::Context::create();
    nvd::grid::BoundaryOptions boundary_options = nvd::pipeline::boundaryFromFlag(
        args->source, args->weights, "--boundary nvd: no shipped weights found; pass --weights FILE or use --boundary analytic");
    boundary_options.flip_tta = args->tta;
    nvd::CanonicalFrame frame;
    if (!args->frame.empty()) frame = nvd::io::readFrameJson(args->frame);
    // Only the field the cells are cut on: for the network that is the bare cloud's, as in
    // nvd reconstruct, which also needs the one with normals for its fitting.
    auto in = nvd::grid::loadOrComputeUdf(*context, args->input, args->resolution,
                                          nvd::pipeline::maskOnlyUdfOptions(boundary_options),
                                          args->frame.empty() ? nullptr : &frame);
    const nvd::BoundaryMask boundary = nvd::pipeline::boundaryOf(*context, in, boundary_options);
    nvd::grid::CellsOptions options;
    options.fill_holes = !args->no_fill;
    options.graph.min_cell_voxels = args->min_cell_voxels;
    options.graph.max_growth = args->max_growth;
    const nvd::grid::CellsResult cells =
        nvd::grid::extractCells(*context, nvd::pipeline::cellField(in, boundary_options), boundary, options);
    std::error_code ec;
    std::filesystem::create_directories(args->output, ec);
    if (ec) throw nvd::Error(args->output + ": cannot create the output folder: " + ec.message());
    const std::string dir = args->output + "/";
    nvd::io::writeGridNpy(dir + "labels.npy", cells.labels);
    nvd::io::writeGridNpy(dir + "boundary.npy", cells.boundary);
    nvd::io::OutputFile graph(dir + "graph.json");
    graph.text(nvd::grid::cellGraphJson(cells, options));
    graph.close();
    std::fprintf(stderr,
                 "nvd cells: %d^3, %zu cells (%zu tiny dropped), %zu edges; udf %.2f s, holes %.2f s, ccl %.2f s, "
                 "graph %.2f s\n",
                 cells.labels.resolution, cells.graph.cell_voxels.size(), cells.graph.dropped.size(),
                 cells.graph.edges.size(), in.seconds, cells.seconds_fill_holes, cells.seconds_components,
                 cells.seconds_graph);
  });
});

}  // namespace
