// nvd-bench udf: UDF + direction field at R^3 from N Poisson-disk-like samples of analytic
// shapes: GPU surface-aware (tangent disks), GPU raw nearest-point baseline and the CPU
// reference, timed in the same run, with accuracy against the exact distance (voxel units,
// band d <= 0.07) and the median angle error of g. Prints one JSON object.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/bench_registry.h"
#include "engine/context.h"
#include "grid/analytic_shapes.h"
#include "grid/udf.h"
#include "grid/udf_accuracy.h"

namespace nvd::bench {

namespace {

struct UdfBenchOptions {
  int resolution = 256;
  int points = 10000;
  std::string shapes = "sphere,box,cylinder";
  std::string cpu_shapes = "sphere";
  uint32_t seed = 1;
  int cell_nodes = 0;  // acceleration cell edge in nodes; 0 = the library's choice
};

template <class Fn>
double seconds(Fn&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Process CPU seconds (all threads, lavapipe's workers included): on a shared machine this
// is what the run would cost, where wall time also counts other people's load.
template <class Fn>
double cpuSeconds(Fn&& fn) {
  const std::clock_t c0 = std::clock();
  fn();
  return double(std::clock() - c0) / CLOCKS_PER_SEC;
}

double loadAverage() {
  std::ifstream f("/proc/loadavg");
  double v = -1;
  f >> v;
  return v;
}

nlohmann::json statsJson(const grid::UdfErrorStats& s) {
  return {{"nodes", s.nodes},
          {"median_voxels", s.median_voxels},
          {"p95_voxels", s.p95_voxels},
          {"max_voxels", s.max_voxels},
          {"median_angle_degrees", s.median_angle_degrees},
          {"p95_angle_degrees", s.p95_angle_degrees}};
}

nlohmann::json accuracyJson(const grid::UdfAccuracy& a) { return {{"band", statsJson(a.band)}, {"far", statsJson(a.far)}}; }

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

void runUdfBench(const UdfBenchOptions& o) {
  gpu::ContextOptions context_options;
  context_options.profiling = std::getenv("NVD_GRID_PROFILE") != nullptr;
  auto ctx = gpu::Context::create(context_options);
  nlohmann::json result = {{"bench", "udf"},
                           {"device", ctx->info().name},
                           {"resolution", o.resolution},
                           {"cell_nodes", o.cell_nodes},
                           {"points", o.points},
                           {"shapes", nlohmann::json::array()}};
  // Warm-up: pipeline creation is a one-off cost, not part of the per-grid time.
  {
    const auto warm = grid::AnalyticShape::make(grid::ShapeKind::Sphere).sample(200, 1);
    grid::computePointUdf(*ctx, warm, 16);
    grid::UdfOptions raw;
    raw.surface_aware = false;
    grid::computePointUdf(*ctx, warm, 16, raw);
  }
  const auto cpu_shapes = split(o.cpu_shapes);
  for (const auto& name : split(o.shapes)) {
    const auto shape = grid::AnalyticShape::fromName(name);
    const PointCloud cloud = shape.sample(o.points, o.seed);
    PointCloud without_normals = cloud;
    without_normals.normals.clear();
    nlohmann::json entry = {{"shape", name}, {"samples", cloud.size()}};
    UdfGrid surface, raw, with_normals;
    double cpu = 0;
    grid::UdfOptions surface_options;
    surface_options.cell_nodes = o.cell_nodes;
    entry["gpu_seconds"] = seconds([&] {
      cpu = cpuSeconds([&] { surface = grid::computePointUdf(*ctx, without_normals, o.resolution, surface_options); });
    });
    entry["gpu_process_cpu_seconds"] = cpu;
    entry["gpu_accuracy"] = accuracyJson(grid::measureUdfAccuracy(surface, shape));
    grid::UdfOptions raw_options = surface_options;
    raw_options.surface_aware = false;
    entry["gpu_raw_seconds"] = seconds([&] {
      cpu = cpuSeconds([&] { raw = grid::computePointUdf(*ctx, without_normals, o.resolution, raw_options); });
    });
    entry["gpu_raw_process_cpu_seconds"] = cpu;
    entry["gpu_raw_accuracy"] = accuracyJson(grid::measureUdfAccuracy(raw, shape));
    entry["gpu_input_normals_seconds"] =
        seconds([&] { with_normals = grid::computePointUdf(*ctx, cloud, o.resolution, surface_options); });
    entry["gpu_input_normals_accuracy"] = accuracyJson(grid::measureUdfAccuracy(with_normals, shape));
    if (std::find(cpu_shapes.begin(), cpu_shapes.end(), name) != cpu_shapes.end()) {
      UdfGrid reference;
      entry["cpu_reference_seconds"] = seconds([&] {
        cpu = cpuSeconds([&] { reference = grid::computePointUdfReference(without_normals, o.resolution); });
      });
      entry["cpu_reference_process_cpu_seconds"] = cpu;
      // The GPU is exact up to far_field (0.105) and uses seed distances beyond.
      const double exact_limit = grid::UdfOptions{}.far_field;
      double max_band_diff = 0, max_far_diff = 0;
      for (size_t n = 0; n < reference.nodeCount(); ++n) {
        const double diff = std::abs(double(surface.data[4 * n]) - reference.data[4 * n]);
        double& slot = reference.data[4 * n] <= exact_limit ? max_band_diff : max_far_diff;
        slot = std::max(slot, diff);
      }
      const double voxel = gridSpacing(o.resolution);
      entry["gpu_vs_cpu_max_diff_voxels_exact_region"] = max_band_diff / voxel;
      entry["gpu_vs_cpu_max_diff_voxels_far_field"] = max_far_diff / voxel;
      entry["cpu_reference_accuracy"] = accuracyJson(grid::measureUdfAccuracy(reference, shape));
    }
    result["shapes"].push_back(entry);
  }
  result["load_average_1m_at_end"] = loadAverage();
  std::cout << result.dump(2) << std::endl;
}

const Registrar udf_bench([](CLI::App& app) {
  auto options = std::make_shared<UdfBenchOptions>();
  CLI::App* cmd = app.add_subcommand("udf", "UDF + direction field from points: GPU vs raw nearest point vs CPU reference");
  cmd->add_option("--resolution", options->resolution, "grid resolution R")->capture_default_str();
  cmd->add_option("--points", options->points, "samples per shape")->capture_default_str();
  cmd->add_option("--shapes", options->shapes, "comma-separated: sphere, box, cylinder")->capture_default_str();
  cmd->add_option("--cpu-shapes", options->cpu_shapes, "shapes that also run the CPU reference")->capture_default_str();
  cmd->add_option("--seed", options->seed, "sampling seed")->capture_default_str();
  cmd->add_option("--cell-nodes", options->cell_nodes, "acceleration cell edge in nodes (0: the library's choice)")
      ->capture_default_str();
  cmd->callback([options] { runUdfBench(*options); });
});

}  // namespace

}  // namespace nvd::bench
