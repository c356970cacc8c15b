// nvd-bench stages: the GPU half of `nvd reconstruct` on one input at R^3, stage by stage:
// the UDF (grid::loadOrComputeUdf), the boundary (grid::computeBoundary: the analytic rule
// and/or the network) and the cells (grid::extractCells, with its steps), each boundary in
// turn and every round timed. The first round pays for pipeline creation, as a first
// reconstruction does; later rounds are the warm figures. Without OpenCASCADE (no fitting), so
// the GPU kit (bench/gpu/) times these stages on a machine that has no nvd CLI. Prints one
// JSON object.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/bench_registry.h"
#include "core/error.h"
#include "engine/context.h"
#include "grid/boundary.h"
#include "grid/cells.h"
#include "grid/device_limits.h"
#include "grid/udf_input.h"
#include "net/inference.h"
#include "net/weights.h"

namespace nvd::bench {

namespace {

struct StagesBenchOptions {
  std::string input;
  int resolution = 256;
  std::vector<std::string> boundaries{"analytic", "nvd"};
  std::string weights = "weights/nvdnet.nvdw";
  int rounds = 2;
};

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

grid::BoundaryOptions boundaryOptions(const std::string& flag, const StagesBenchOptions& o) {
  if (flag != "analytic" && flag != "nvd") throw Error("stages bench: --boundary takes analytic and/or nvd, not " + flag);
  grid::BoundaryOptions options = grid::boundaryOptionsFromFlag(flag);
  if (options.source == grid::BoundarySource::Network) {
    if (!net::patchesTileResolution(o.resolution))
      throw Error("stages bench: the network boundary needs R a multiple of 16 from 32, not " +
                  std::to_string(o.resolution));
    options.path = o.weights;
    (void)net::readUNetWeights(options.path);  // a bad weight file fails before any GPU work
  }
  return options;
}

// One round of one boundary, as pipeline::computeCells runs it: with the network, a cloud with
// normals also gets its bare-cloud (PCA) UDF from the same pass, and the network and the
// cells read that field (pipeline::cellField).
nlohmann::ordered_json runRound(gpu::Context& ctx, const StagesBenchOptions& o, const std::string& flag,
                                const grid::BoundaryOptions& boundary) {
  const bool network = boundary.source == grid::BoundarySource::Network;
  ctx.resetDeviceMemoryPeak();
  const auto t_udf = Clock::now();
  const grid::UdfInput in = grid::loadOrComputeUdf(ctx, o.input, o.resolution, grid::UdfOptions{}, nullptr, network);
  const double udf_wall = since(t_udf);
  const UdfGrid& field = network && !in.pca_udf.data.empty() ? in.pca_udf : in.udf;
  const auto t_boundary = Clock::now();
  const BoundaryMask mask = grid::computeBoundary(ctx, field, boundary);
  const double boundary_seconds = since(t_boundary);
  const auto t_cells = Clock::now();
  const grid::CellsResult cells = grid::extractCells(ctx, field, mask);
  const double cells_seconds = since(t_cells);
  const VkDeviceSize peak = ctx.deviceMemoryPeak();
  ctx.releaseKeptMemory();
  nlohmann::ordered_json j;
  j["boundary"] = flag;
  j["input_kind"] = in.kind;
  j["elements"] = in.elements;
  j["normals"] = in.normals;
  j["udf_seconds"] = in.seconds;            // the UDF computation (loadOrComputeUdf's own figure)
  j["udf_wall_seconds"] = udf_wall;         // plus reading the file and choosing the frame
  j["boundary_seconds"] = boundary_seconds;
  j["cells_seconds"] = cells_seconds;
  j["fill_holes_seconds"] = cells.seconds_fill_holes;
  j["components_seconds"] = cells.seconds_components;
  j["graph_seconds"] = cells.seconds_graph;
  j["total_seconds"] = udf_wall + boundary_seconds + cells_seconds;
  j["cells"] = cells.graph.cell_voxels.size();
  j["components"] = cells.components;
  j["device_memory_peak_mib"] = double(peak) / double(1 << 20);
  return j;
}

void runStagesBench(const StagesBenchOptions& o) {
  if (o.input.empty()) throw Error("stages bench: --input is required");
  if (o.rounds < 1) throw Error("stages bench: --rounds must be >= 1");
  grid::checkResolution(o.resolution);
  std::vector<grid::BoundaryOptions> boundaries;
  for (const std::string& flag : o.boundaries) boundaries.push_back(boundaryOptions(flag, o));
  auto ctx = gpu::Context::create(gpu::ContextOptions{});
  const int largest = grid::largestResolution(ctx->info());
  if (o.resolution > largest)
    throw Error("stages bench: R = " + std::to_string(o.resolution) + " is past this device's largest grid, " +
                std::to_string(largest));
  nlohmann::ordered_json out;
  out["bench"] = "stages";
  out["device"] = ctx->info().name;
  out["driver"] = ctx->info().driver;
  out["input"] = o.input;
  out["resolution"] = o.resolution;
  out["weights"] = o.weights;
  nlohmann::ordered_json runs = nlohmann::json::array();
  nlohmann::ordered_json warm = nlohmann::json::object();
  for (int round = 0; round < o.rounds; ++round)
    for (size_t b = 0; b < boundaries.size(); ++b) {
      nlohmann::ordered_json r = runRound(*ctx, o, o.boundaries[b], boundaries[b]);
      r["round"] = round;
      // The best later round per boundary; with one round, the only one (then cold).
      const std::string& key = o.boundaries[b];
      const bool warm_round = o.rounds == 1 || round > 0;
      if (warm_round && (!warm.contains(key) || r["total_seconds"].get<double>() < warm[key]["total_seconds"].get<double>()))
        warm[key] = r;
      runs.push_back(r);
    }
  out["runs"] = runs;
  out["best_warm"] = warm;
  std::cout << out.dump(2) << std::endl;
}

const Registrar stages_bench([](CLI::App& app) {
  auto o = std::make_shared<StagesBenchOptions>();
  CLI::App* cmd = app.add_subcommand("stages", "UDF, boundary and cells of one input at R^3, every stage timed");
  cmd->add_option("--input", o->input, "a point cloud or mesh (any format nvd reads)")->required();
  cmd->add_option("--resolution", o->resolution, "grid resolution R")->capture_default_str();
  cmd->add_option("--boundary", o->boundaries, "analytic and/or nvd (the network), comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--weights", o->weights, "the network's weight file")->capture_default_str();
  cmd->add_option("--rounds", o->rounds, "rounds over the boundaries (the first pays for pipeline creation)")
      ->capture_default_str();
  cmd->callback([o] { runStagesBench(*o); });
});

}  // namespace

}  // namespace nvd::bench
