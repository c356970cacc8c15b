// `--boundary both` (pipeline::ReconstructionRequest::pick_against_analytic): both boundaries'
// cells are fitted, and the run keeps exactly what the single-boundary run of the better one
// gives, with both candidates' errors in its info.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "fit/support_fit_error.h"
#include "grid/analytic_shapes.h"
#include "grid/boundary.h"
#include "pipeline/run_reconstruction.h"
#include "tests/support/gpu_test.h"

using namespace nvd;

namespace {

class PickBoundary : public nvd::testing::GpuTest {};

const std::string kWeights = std::string(NVD_SOURCE_DIR) + "/weights/nvdnet.nvdw";

pipeline::ReconstructionRun runOn(gpu::Context& context, const PointCloud& points, const std::string& flag) {
  static const CanonicalFrame frame;
  pipeline::ReconstructionRequest request;
  request.input = "box";
  request.points = &points;
  request.frame = &frame;
  request.resolution = 64;
  pipeline::setReconstructionBoundary(request, flag, kWeights, "no weights");
  request.solid = false;
  pipeline::ReconstructionRun run = pipeline::computeCells(context, request);
  pipeline::fitAndSolid(run, request);
  return run;
}

TEST_F(PickBoundary, KeepsTheSingleBoundaryRunThatFitsBetter) {
  const grid::AnalyticShape box = grid::AnalyticShape::make(grid::ShapeKind::Box);
  const PointCloud points = box.sample(4000, 5);
  const pipeline::ReconstructionRun network = runOn(context(), points, "nvd");
  const pipeline::ReconstructionRun analytic = runOn(context(), points, "analytic");
  const pipeline::ReconstructionRun both = runOn(context(), points, "both");

  const double network_error = fit::supportWeightedFitError(network.model);
  const double analytic_error = fit::supportWeightedFitError(analytic.model);
  ASSERT_EQ(both.info.boundary_candidates.size(), 2u);
  EXPECT_EQ(both.info.boundary_candidates[0].boundary, "network");
  EXPECT_EQ(both.info.boundary_candidates[0].fit_error, network_error);
  EXPECT_EQ(both.info.boundary_candidates[0].surfaces, int(network.model.surfaces.size()));
  EXPECT_EQ(both.info.boundary_candidates[1].boundary, "analytic");
  EXPECT_EQ(both.info.boundary_candidates[1].fit_error, analytic_error);
  EXPECT_EQ(both.info.boundary_candidates[1].surfaces, int(analytic.model.surfaces.size()));

  // The winner, from the measurement rather than from the rule under test: on this box the
  // analytic boundary's model fits a little closer (support fit error 1.285e-4 against the
  // network's 1.326e-4).
  std::printf("support fit error: network %.4g, analytic %.4g; kept %s\n", network_error, analytic_error,
              both.info.boundary.c_str());
  EXPECT_LT(analytic_error, network_error);
  EXPECT_EQ(both.info.boundary, analytic.info.boundary);
  const pipeline::ReconstructionRun& kept = analytic;
  // What is kept is the box: six planes, one per face, each within a quarter voxel of it.
  const double voxel = 2.0 / (64 - 1);
  ASSERT_EQ(both.model.surfaces.size(), 6u);
  int faces_found[3][2] = {};
  for (const auto& s : both.model.surfaces) {
    ASSERT_EQ(s.surface.type, SurfaceType::Plane);
    int axis = 0;
    s.surface.axis.cwiseAbs().maxCoeff(&axis);
    EXPECT_GT(std::abs(s.surface.axis[axis]), std::cos(M_PI / 180)) << "plane tilted over 1 degree";
    const double offset = s.surface.location.dot(s.surface.axis) / s.surface.axis[axis];
    EXPECT_NEAR(std::abs(offset), box.halfExtent()[axis], 0.25 * voxel) << "axis " << axis;
    ++faces_found[axis][offset > 0];
  }
  for (const auto& axis : faces_found)
    for (int found : axis) EXPECT_EQ(found, 1);
  EXPECT_EQ(both.cells.labels.data, kept.cells.labels.data);
  ASSERT_EQ(both.model.surfaces.size(), kept.model.surfaces.size());
  for (size_t s = 0; s < kept.model.surfaces.size(); ++s) {
    EXPECT_EQ(both.model.surfaces[s].nodes, kept.model.surfaces[s].nodes);
    EXPECT_EQ(both.model.surfaces[s].error, kept.model.surfaces[s].error);
  }
  EXPECT_EQ(both.model.curves.size(), kept.model.curves.size());
  EXPECT_FALSE(both.analytic_cells.has_value());
}

TEST_F(PickBoundary, NeedsTheNetwork) {
  EXPECT_TRUE(pipeline::picksBetweenBoundaries("both"));
  EXPECT_FALSE(pipeline::picksBetweenBoundaries("nvd"));
  pipeline::ReconstructionRequest request;
  pipeline::setReconstructionBoundary(request, "both", kWeights, "no weights");
  EXPECT_EQ(request.boundary.source, grid::BoundarySource::Network);
  EXPECT_TRUE(request.pick_against_analytic);
  pipeline::setReconstructionBoundary(request, "analytic", kWeights, "no weights");
  EXPECT_EQ(request.boundary.source, grid::BoundarySource::Analytic);
  EXPECT_FALSE(request.pick_against_analytic);
  EXPECT_THROW(pipeline::setReconstructionBoundary(request, "both", "/nonexistent/weights.nvdw", "no weights"), Error);
  // A mask alone has no second fit to pick with.
  EXPECT_THROW(pipeline::boundaryFromFlag("both", kWeights, "no weights"), Error);
}

TEST_F(PickBoundary, OverTheMemoryBudgetSaysTheRuleNeedsLess) {
  const PointCloud points = grid::AnalyticShape::make(grid::ShapeKind::Box).sample(2000, 5);
  const VkDeviceSize budget = context().memoryBudget();
  // 64^3 UDFs take 4 MiB each: the first fits, the bare-cloud one beside it does not.
  context().setMemoryBudget(6ull << 20);
  std::string message;
  try {
    runOn(context(), points, "both");
  } catch (const Error& e) {
    message = e.what();
  }
  context().setMemoryBudget(budget);
  EXPECT_EQ(message.rfind("device memory:", 0), 0u) << message;
  EXPECT_NE(message.find("or --boundary analytic"), std::string::npos) << message;
}

TEST_F(PickBoundary, IsTheDefaultWhereTheNetworkTilesTheGrid) {
  if (!grid::networkBoundaryAvailable()) GTEST_SKIP() << "this build has no network boundary";
  EXPECT_EQ(pipeline::defaultBoundaryFlag(kWeights, 256), "both");
  EXPECT_EQ(pipeline::defaultBoundaryFlag(kWeights, 64), "both");
  EXPECT_EQ(pipeline::defaultBoundaryFlag(kWeights, 100), "analytic");
  EXPECT_EQ(pipeline::defaultBoundaryFlag(kWeights, 16), "analytic");
  EXPECT_EQ(pipeline::defaultBoundaryFlag(kWeights, 0), "analytic");
}

}  // namespace
