// nvd-bench cells: hole filling + 26-connected components at R^3 on the GPU against the CPU
// references, same input, same run. Input: the exact UDF of the analytic box mesh (computed
// once on the GPU, not timed here) and its analytic boundary mask with band/border marking.
// With --input (a part's cloud, mesh or UDF .npy) and --boundary (analytic or a mask .npy):
// the whole cells stage of `nvd reconstruct` (grid::extractCells) on that part, split into its
// steps. Prints one JSON object.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/bench_registry.h"
#include "engine/context.h"
#include "grid/analytic_shapes.h"
#include "grid/boundary.h"
#include "grid/ccl.h"
#include "grid/cells.h"
#include "grid/hole_filling.h"
#include "grid/udf.h"
#include "grid/udf_input.h"

namespace nvd::bench {

namespace {

struct CellsBenchOptions {
  int resolution = 256;
  int repeats = 2;
  bool cpu = true;
  std::string input, boundary = "analytic";
};

template <class Fn>
double seconds(Fn&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double loadAverage() {
  std::ifstream f("/proc/loadavg");
  double load = -1;
  f >> load;
  return load;
}

// The cells stage of a real part, as `nvd reconstruct` runs it (its first call pays for the
// pipelines, as a reconstruction does; the best of the repeats is the warm figure).
void runPartCellsBench(gpu::Context& ctx, const CellsBenchOptions& o) {
  const grid::UdfInput in = grid::loadOrComputeUdf(ctx, o.input, o.resolution);
  const BoundaryMask mask = grid::computeBoundary(ctx, in.udf, grid::boundaryOptionsFromFlag(o.boundary));
  nlohmann::json runs = nlohmann::json::array();
  double best = 1e30;
  grid::CellsResult r;
  for (int k = 0; k < std::max(1, o.repeats) + 1; ++k) {
    const double total = seconds([&] { r = grid::extractCells(ctx, in.udf, mask); });
    runs.push_back({{"seconds", total},
                    {"fill_holes", r.seconds_fill_holes},
                    {"components", r.seconds_components},
                    {"graph", r.seconds_graph}});
    if (k > 0) best = std::min(best, total);
  }
  std::cout << nlohmann::json{{"bench", "cells"},
                              {"device", ctx.info().name},
                              {"input", o.input},
                              {"boundary", o.boundary},
                              {"resolution", in.udf.resolution},
                              {"cells", r.graph.cell_voxels.size()},
                              {"components", r.components},
                              {"runs", runs},
                              {"best_warm_seconds", best},
                              {"load_average_1m", loadAverage()}}
                   .dump(2)
            << std::endl;
}

void runCellsBench(const CellsBenchOptions& o) {
  gpu::ContextOptions context_options;
  context_options.profiling = std::getenv("NVD_GRID_PROFILE") != nullptr;
  auto ctx = gpu::Context::create(context_options);
  if (!o.input.empty()) return runPartCellsBench(*ctx, o);
  const auto box = grid::AnalyticShape::make(grid::ShapeKind::Box);
  const UdfGrid udf = grid::computeMeshUdf(*ctx, box.boxMesh(), o.resolution);
  const BoundaryMask marked = grid::markBandAndBorder(udf, grid::analyticBoundary(udf));
  Grid3<uint8_t> warm(8, 1, 1);
  grid::labelComponents(*ctx, warm);  // pipeline creation outside the timings

  BoundaryMask filled;
  grid::Components gpu_cells;
  double fill_best = 1e30, ccl_best = 1e30;
  for (int r = 0; r < std::max(1, o.repeats); ++r) {
    fill_best = std::min(fill_best, seconds([&] { filled = grid::fillHolesAlongRays(*ctx, udf, marked); }));
    Grid3<uint8_t> fg(o.resolution, 1);
    for (size_t v = 0; v < fg.data.size(); ++v) fg.data[v] = filled.data[v] ? 0 : 1;
    ccl_best = std::min(ccl_best, seconds([&] { gpu_cells = grid::labelComponents(*ctx, fg); }));
  }
  size_t band = 0;
  for (size_t v = 0; v < udf.nodeCount(); ++v) band += udf.data[4 * v] <= 0.07f;
  nlohmann::json result = {{"bench", "cells"},
                           {"device", ctx->info().name},
                           {"resolution", o.resolution},
                           {"band_voxels", band},
                           {"components", gpu_cells.count},
                           {"gpu_fill_holes_seconds", fill_best},
                           {"gpu_ccl_seconds", ccl_best},
                           {"gpu_fill_holes_plus_ccl_seconds", fill_best + ccl_best},
                           {"note", "GPU times include host packing and transfers; best of repeats"}};
  result["load_average_1m"] = loadAverage();
  if (o.cpu) {
    BoundaryMask cpu_filled;
    grid::Components cpu_cells;
    result["cpu_fill_holes_seconds"] = seconds([&] { cpu_filled = grid::fillHolesAlongRaysReference(udf, marked); });
    Grid3<uint8_t> fg(o.resolution, 1);
    for (size_t v = 0; v < fg.data.size(); ++v) fg.data[v] = cpu_filled.data[v] ? 0 : 1;
    result["cpu_ccl_seconds"] = seconds([&] { cpu_cells = grid::labelComponentsReference(fg); });
    size_t differ = 0;
    for (size_t v = 0; v < filled.data.size(); ++v) differ += (filled.data[v] != 0) != (cpu_filled.data[v] != 0);
    result["fill_holes_voxels_differing"] = differ;
    result["labels_identical"] = cpu_cells.labels.data == gpu_cells.labels.data;
  }
  std::cout << result.dump(2) << std::endl;
}

const Registrar cells_bench([](CLI::App& app) {
  auto options = std::make_shared<CellsBenchOptions>();
  CLI::App* cmd = app.add_subcommand("cells", "Hole filling + CCL at R^3: GPU vs CPU reference");
  cmd->add_option("--resolution", options->resolution, "grid resolution R")->capture_default_str();
  cmd->add_option("--repeats", options->repeats, "GPU repetitions (best is reported)")->capture_default_str();
  cmd->add_flag("!--no-cpu", options->cpu, "skip the CPU references");
  cmd->add_option("--input", options->input,
                  "a part's point cloud, mesh or UDF .npy: time nvd reconstruct's whole cells stage on it instead");
  cmd->add_option("--boundary", options->boundary, "with --input: analytic or a boundary mask .npy")->capture_default_str();
  cmd->callback([options] { runCellsBench(*options); });
});

}  // namespace

}  // namespace nvd::bench
