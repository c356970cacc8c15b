// Training features (exact CPU point UDF at the patch nodes) against what inference feeds the
// network: the GPU UDF of the same cloud (grid::computePointUdf), which is exact up to
// far_field and keeps a jump-flooded seed distance beyond it (an upper bound within one cell
// diagonal of grid/udf.cpp's acceleration cells). Prints the differences inside the patches
// of one generated part.
// NVD_PATCH_GPU_RESOLUTION=256 measures at the training resolution (default 128, ~seconds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cad/ground_truth.h"
#include "grid/udf.h"
#include "synth/generate_part.h"
#include "tests/support/gpu_test.h"
#include "train/build_patches.h"

namespace nvd::train {
namespace {

class TrainPatchUdfGpu : public nvd::testing::GpuTest {};

struct Stats {
  size_t nodes = 0;
  double sum = 0, max = 0;
  void add(double e) {
    ++nodes;
    sum += e;
    max = std::max(max, e);
  }
  double mean() const { return nodes ? sum / double(nodes) : 0.0; }
};

TEST_F(TrainPatchUdfGpu, PatchFeaturesMatchTheGpuUdfInTheBand) {
  int resolution = 128;
  if (const char* r = std::getenv("NVD_PATCH_GPU_RESOLUTION")) resolution = std::atoi(r);
  const uint64_t seed = 1;
  const cad::GroundTruth gt = cad::extractGroundTruth(synth::generatePart(seed).shape);
  PatchBuildOptions o;
  o.resolution = resolution;
  const PartPatches part = buildPatchesOfGroundTruth(gt, seed, o);
  grid::UdfOptions uo;
  uo.use_input_normals = false;
  const UdfGrid gpu = grid::computePointUdf(context(), sampleScan(gt, seed, o.points, part.file.noise), resolution, uo);

  Stats band, all, far;
  double band_angle = 0, band_angle_sum = 0;
  size_t band_turned = 0;  // g differs by over 1 degree: near-ties of two disks (medial nodes)
  for (const TrainingPatch& p : part.file.patches)
    for (int i = 0; i < kPatchEdge; ++i)
      for (int j = 0; j < kPatchEdge; ++j)
        for (int k = 0; k < kPatchEdge; ++k) {
          const size_t v = size_t((i * kPatchEdge + j) * kPatchEdge + k);
          const float cpu_d = p.features[v];
          const float gpu_d = gpu.at(p.origin[0] + i, p.origin[1] + j, p.origin[2] + k, 0);
          const double e = std::abs(double(gpu_d) - double(cpu_d));
          all.add(e);
          ASSERT_GE(gpu_d, cpu_d - 1e-5f);  // the seed distance is an upper bound (its excess: tests/grid)
          if (cpu_d > uo.far_field) far.add(e);
          if (cpu_d > o.band) continue;
          band.add(e);
          ASSERT_NEAR(gpu_d, cpu_d, 1e-5f);
          double dot = 0;
          for (int c = 1; c < 4; ++c)
            dot += double(p.features[size_t(c) * kPatchVoxelCount + v]) *
                   double(gpu.at(p.origin[0] + i, p.origin[1] + j, p.origin[2] + k, c));
          const double angle = std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / 3.14159265358979;
          band_angle = std::max(band_angle, angle);
          band_angle_sum += angle;
          band_turned += angle > 1.0;
        }
  std::printf("R=%d, %zu patches, noise %.4f: |d_gpu - d_cpu| band nodes (%zu) mean %.3g max %.3g, angle mean %.3g "
              "max %.3g deg, %zu over 1 deg; all patch nodes (%zu) mean %.3g max %.3g; beyond far_field %.3f (%zu "
              "nodes, %.1f%%) mean %.3g max %.3g\n",
              resolution, part.file.patches.size(), double(part.file.noise), band.nodes, band.mean(), band.max,
              band_angle_sum / double(std::max<size_t>(band.nodes, 1)), band_angle, band_turned, all.nodes,
              all.mean(), all.max, double(uo.far_field), far.nodes, 100.0 * double(far.nodes) / double(all.nodes),
              far.mean(), far.max);
  EXPECT_GT(band.nodes, 10000u);
  // g differs by the GPU's and the CPU's PCA normals in float (grid/udf_test: |n.n'| > 0.999),
  // and where two disks are equally near (a medial node) each side may pick the other one.
  EXPECT_LT(band_angle_sum / double(band.nodes), 0.05);
  EXPECT_LT(double(band_turned), 1e-4 * double(band.nodes));
}

}  // namespace
}  // namespace nvd::train
