// pipeline::boundaryOf: the network sees the UDF of the bare cloud it was trained on (and the
// cells are cut on it: cellField), whatever UDF the fitting uses, whether it is computed there
// or came from the UDF pass; the other sources use the input's UDF as it is.
#include <gtest/gtest.h>

#include <string>

#include "grid/analytic_shapes.h"
#include "grid/boundary.h"
#include "grid/udf.h"
#include "grid/udf_input.h"
#include "pipeline/run_reconstruction.h"
#include "tests/support/gpu_test.h"

using namespace nvd;

namespace {

class BoundaryOf : public nvd::testing::GpuTest {};

constexpr int kResolution = 32;

grid::UdfInput cylinderWithNormals(gpu::Context& context) {
  grid::UdfInput in;
  in.points = grid::AnalyticShape::make(grid::ShapeKind::Cylinder).sample(3000, 11);
  in.udf = grid::computePointUdf(context, in.points, kResolution);
  in.input_normals = true;
  in.kind = "point cloud";
  return in;
}

TEST_F(BoundaryOf, NetworkGetsTheBareCloudUdfWhenTheCloudHasNormals) {
  grid::UdfInput in = cylinderWithNormals(context());
  ASSERT_TRUE(in.points.hasNormals());
  const grid::BoundaryOptions network =
      pipeline::boundaryFromFlag("nvd", std::string(NVD_SOURCE_DIR) + "/weights/nvdnet.nvdw", "no weights");
  double feature_seconds = -1;
  const BoundaryMask mask = pipeline::boundaryOf(context(), in, network, &feature_seconds);
  EXPECT_GT(feature_seconds, 0.0);

  const UdfGrid bare = grid::computePointUdf(context(), in.points, kResolution, pipeline::maskOnlyUdfOptions(network));
  EXPECT_EQ(in.pca_udf.data, bare.data) << "the network's UDF is kept for the cells";
  EXPECT_EQ(&pipeline::cellField(in, network), &in.pca_udf);
  EXPECT_EQ(mask.data, grid::computeBoundary(context(), bare, network).data);
  // The two UDFs give different masks here, so the check above can tell which one was used.
  EXPECT_NE(mask.data, grid::computeBoundary(context(), in.udf, network).data);

  // From the UDF pass (nvd reconstruct): the same mask, nothing computed again.
  grid::UdfInput paired;
  paired.points = in.points;
  grid::computeCloudUdf(context(), paired, kResolution, {}, true);
  EXPECT_EQ(paired.udf.data, in.udf.data);
  EXPECT_EQ(pipeline::boundaryOf(context(), paired, network, &feature_seconds).data, mask.data);
  EXPECT_EQ(feature_seconds, 0.0);

  // A UDF that already ignored the normals is used as it is.
  grid::UdfInput bare_in;
  bare_in.points = in.points;
  bare_in.udf = bare;
  bare_in.input_normals = false;
  EXPECT_EQ(pipeline::boundaryOf(context(), bare_in, network, &feature_seconds).data, mask.data);
  EXPECT_EQ(feature_seconds, 0.0);
  EXPECT_TRUE(bare_in.pca_udf.data.empty());
  EXPECT_EQ(&pipeline::cellField(bare_in, network), &bare_in.udf);
}

TEST_F(BoundaryOf, AnalyticUsesTheInputUdf) {
  grid::UdfInput in = cylinderWithNormals(context());
  const grid::BoundaryOptions analytic = pipeline::boundaryFromFlag("analytic", "", "no weights");
  double feature_seconds = -1;
  EXPECT_EQ(pipeline::boundaryOf(context(), in, analytic, &feature_seconds).data,
            grid::computeBoundary(context(), in.udf, analytic).data);
  EXPECT_EQ(feature_seconds, 0.0);
  EXPECT_EQ(&pipeline::cellField(in, analytic), &in.udf);
}

}  // namespace
