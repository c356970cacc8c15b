#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "grid/analytic_shapes.h"
#include "grid/udf.h"
#include "grid/udf_input.h"
#include "io/ply.h"
#include "tests/support/gpu_test.h"

using namespace nvd;
using namespace nvd::grid;

namespace {

class GridUdf : public nvd::testing::GpuTest {};

double angleDegrees(const Vec3f& a, const Vec3f& b) {
  return std::acos(std::clamp(double(a.dot(b)), -1.0, 1.0)) * 180.0 / 3.14159265358979;
}

Vec3f direction(const UdfGrid& g, size_t node) {
  return Vec3f(g.data[node * 4 + 1], g.data[node * 4 + 2], g.data[node * 4 + 3]);
}

}  // namespace

TEST_F(GridUdf, PointDisksMatchReference) {
  const auto cloud = AnalyticShape::make(ShapeKind::Cylinder).sample(600, 3);
  UdfOptions o;
  const auto gpu_disks = computePointDisks(context(), cloud, 48, o);
  const auto cpu_disks = computePointDisksReference(cloud, o);
  ASSERT_EQ(gpu_disks.size(), cpu_disks.size());
  for (size_t i = 0; i < cpu_disks.size(); ++i) {
    EXPECT_NEAR(gpu_disks[i].radius, cpu_disks[i].radius, 1e-5f) << i;
    EXPECT_GT(std::abs(gpu_disks[i].normal.dot(cpu_disks[i].normal)), 0.999f) << i;
  }
}

TEST_F(GridUdf, PointUdfMatchesReference) {
  const auto cloud = AnalyticShape::make(ShapeKind::Box).sample(1500, 5);
  for (bool surface_aware : {true, false}) {
    UdfOptions o;
    o.surface_aware = surface_aware;
    const int R = 37;  // odd, not a multiple of the cell size
    const UdfGrid gpu_udf = computePointUdf(context(), cloud, R, o);
    const UdfGrid cpu_udf = computePointUdfReference(cloud, R, o);
    const double voxel = gridSpacing(R), cell = voxel * defaultUdfCellNodes(R);
    size_t near = 0, far = 0;
    double far_error = 0;
    for (size_t n = 0; n < gpu_udf.nodeCount(); ++n) {
      const float d = cpu_udf.data[4 * n];
      if (d <= o.far_field - 0.1 * cell) {
        ++near;
        ASSERT_NEAR(gpu_udf.data[4 * n], d, 1e-5f) << n;
        ASSERT_LT(angleDegrees(direction(gpu_udf, n), direction(cpu_udf, n)), 0.5) << n;
      } else {  // seed distance: an upper bound, provably within one cell diagonal of exact
        ASSERT_GE(gpu_udf.data[4 * n], d - 1e-5f) << n;
        ASSERT_LE(gpu_udf.data[4 * n], d + std::sqrt(3.0) * cell) << n;
        far_error += gpu_udf.data[4 * n] - d;
        ++far;
      }
    }
    EXPECT_GT(near, 1000u);
    EXPECT_LT(far_error / double(far), 0.05 * cell) << "mean far-field excess";
  }
}

TEST_F(GridUdf, CubeMeshMatchesAnalyticDistance) {
  const auto box = AnalyticShape::make(ShapeKind::Box);
  const auto mesh = box.boxMesh();
  UdfOptions o;
  o.far_field = 10.f;  // exact everywhere
  o.cell_nodes = 8;    // few cells: every cell lists every triangle
  const int R = 41;
  const UdfGrid gpu_udf = computeMeshUdf(context(), mesh, R, o);
  const UdfGrid cpu_udf = computeMeshUdfReference(mesh, R);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const size_t n = gpu_udf.node(i, j, k);
        const Vec3d x = gpu_udf.position(i, j, k);
        const Vec3d q = box.closestPoint(x);
        const double d = (q - x).norm();
        ASSERT_NEAR(gpu_udf.data[4 * n], d, 2e-6) << i << " " << j << " " << k;
        ASSERT_NEAR(cpu_udf.data[4 * n], d, 2e-6);
        if (d > 1e-3) {
          ASSERT_LT(angleDegrees(direction(gpu_udf, n), ((q - x) / d).cast<float>()), 0.05);
        }
      }
}

TEST_F(GridUdf, RejectsBadInput) {
  PointCloud empty;
  EXPECT_THROW(computePointUdf(context(), empty, 16), nvd::Error);
  PointCloud one;
  one.points.push_back(Vec3f(0, 0, 0));
  EXPECT_THROW(computePointUdf(context(), one, 1), nvd::Error);
  one.points.push_back(Vec3f(NAN, 0, 0));
  EXPECT_THROW(computePointUdf(context(), one, 8), nvd::Error);
  TriangleMesh bad;
  bad.vertices.push_back(Vec3f(0, 0, 0));
  bad.triangles.push_back(Eigen::Vector3i(0, 1, 2));
  EXPECT_THROW(computeMeshUdf(context(), bad, 8), nvd::Error);
}

// A single point: every node's distance is exact even through the far-field shortcut.
TEST_F(GridUdf, SinglePointIsExactEverywhere) {
  PointCloud one;
  one.points.push_back(Vec3f(0.1f, -0.2f, 0.3f));
  UdfOptions o;
  o.surface_aware = false;
  const int R = 20;
  const UdfGrid g = computePointUdf(context(), one, R, o);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const Vec3d x = g.position(i, j, k);
        ASSERT_NEAR(g.at(i, j, k, 0), (x - one.points[0].cast<double>()).norm(), 1e-5);
      }
}

// A cloud over UdfOptions::max_points is thinned evenly through the file before the UDF, and
// says so; the element count stays the file's.
TEST_F(GridUdf, LargeCloudsAreThinned) {
  const auto cloud = AnalyticShape::make(ShapeKind::Cylinder).sample(5000, 3);
  io::PlyPoints ply;
  ply.points = cloud.points;
  const std::string path = ::testing::TempDir() + "nvd_thinned_cloud.ply";
  io::writePlyPoints(path, ply);
  UdfOptions o;
  o.max_points = 1000;
  const UdfInput thinned = loadOrComputeUdf(context(), path, 32, o);
  EXPECT_EQ(thinned.points.size(), 1000u);
  EXPECT_EQ(thinned.elements, 5000u);
  EXPECT_NE(thinned.kind.find("thinned to 1000 points"), std::string::npos) << thinned.kind;
  EXPECT_EQ(thinned.udf.resolution, 32);
  o.max_points = 0;
  const UdfInput whole = loadOrComputeUdf(context(), path, 32, o);
  EXPECT_EQ(whole.points.size(), 5000u);
  EXPECT_EQ(whole.kind, "point cloud");
  // The thinned cloud still describes the same surface: its UDF is close to the whole one's.
  double worst = 0;
  for (size_t n = 0; n < whole.udf.nodeCount(); ++n)
    worst = std::max(worst, double(std::abs(whole.udf.data[n * 4] - thinned.udf.data[n * 4])));
  EXPECT_LT(worst, 4 * gridSpacing(32));
  std::remove(path.c_str());
}

// The pair shares everything but the disks' normals, so each of its grids must be exactly the
// grid of a single pass with those normals; the two must differ, or this could not tell.
TEST_F(GridUdf, PairEqualsTheTwoSingleComputations) {
  PointCloud cloud = AnalyticShape::make(ShapeKind::Cylinder).sample(1500, 7);
  ASSERT_TRUE(cloud.hasNormals());
  for (size_t i = 0; i < cloud.size(); ++i)  // tilt the given normals away from the PCA ones
    cloud.normals[i] = (cloud.normals[i] + Vec3f(0.3f, 0.f, 0.f)).normalized();
  const int R = 37;
  const PointUdfPair pair = computePointUdfPair(context(), cloud, R);
  UdfOptions pca;
  pca.use_input_normals = false;
  const UdfGrid with_normals = computePointUdf(context(), cloud, R);
  const UdfGrid pca_normals = computePointUdf(context(), cloud, R, pca);
  EXPECT_EQ(pair.with_normals.data, with_normals.data);
  EXPECT_EQ(pair.pca_normals.data, pca_normals.data);
  EXPECT_NE(pair.with_normals.data, pair.pca_normals.data);

  PointCloud bare = cloud;
  bare.normals.clear();
  EXPECT_THROW(computePointUdfPair(context(), bare, R), Error);
  EXPECT_THROW(computePointUdfPair(context(), PointCloud{}, R), Error);
}
