// The noise estimate and the denoising of a noisy cloud, on CAD parts sampled as nvd gt
// samples them with Gaussian noise of 0.5 % and 1 % of the diagonal (1 and 2 voxels at
// R = 256): the estimate against the noise put in; the denoised points' distance from the true
// surface (along the true normal) against the noisy points', over all points and within two
// voxels of an edge, where a fit across both faces would round the edge and move the points
// off both. The bounds are a margin over what was measured (printed with each check).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../cad/cad_test_shapes.h"
#include "core/grid.h"
#include "core/kd_tree.h"
#include "noisy_cad_cloud.h"
#include "normals/denoise_points.h"
#include "normals/estimate_noise.h"
#include "normals/normal_accuracy.h"
#include "normals/prepare_cloud.h"

namespace nvd {
namespace {

using test::Sample;
using test::sampled;

const double kVoxel = gridSpacing(256);

// Points whose true neighbours within this many voxels include another face (normals 30 deg
// apart): the samples are about 2.5 voxels apart, the denoising's neighbourhoods 30 across.
constexpr double kEdgeVoxels = 6;

std::vector<bool> nearEdge(const Sample& s) {
  const KdTree tree(s.true_points);
  std::vector<bool> near(s.true_points.size(), false);
  for (size_t i = 0; i < s.true_points.size(); ++i)
    tree.forEachWithin(s.true_points[i], float(kEdgeVoxels * kVoxel), [&](int j) {
      if (s.true_normals[i].dot(s.true_normals[j]) < std::cos(30 * M_PI / 180)) near[i] = true;
    });
  return near;
}

// RMS of the points' offsets from their true samples along the true normals: over all points
// and over those near an edge.
std::pair<double, double> surfaceOffsetRms(const std::vector<Vec3f>& points, const Sample& s,
                                           const std::vector<bool>& near_edge) {
  double all = 0, edge = 0;
  size_t edges = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const double d = (points[i] - s.true_points[i]).dot(s.true_normals[i]);
    all += d * d;
    if (near_edge[i]) edge += d * d, ++edges;
  }
  return {std::sqrt(all / double(points.size())), edges ? std::sqrt(edge / double(edges)) : 0.0};
}

PointCloud withTrueNormals(const Sample& s) {
  PointCloud cloud = s.bare;
  cloud.normals = s.true_normals;
  return cloud;
}

TEST(EstimateNoise, ReadsTheNoisePutIn) {
  const TopoDS_Shape shapes[] = {cad::test::makeBox(1, 1, 1), cad::test::makeCylinderWithHole(),
                                 cad::test::makeFilletedBox(1, 0.15)};
  for (const TopoDS_Shape& shape : shapes) {
    EXPECT_LT(normals::estimateNoise(sampled(shape, 0).bare), 0.05 * kVoxel);
    for (double share : {0.005, 0.01}) {
      const double truth = share * test::kCanonicalDiagonal;
      const double estimate = normals::estimateNoise(sampled(shape, share).bare);
      std::printf("noise %.3f %% of the diagonal: estimated %.5f, true %.5f\n", 100 * share, estimate, truth);
      EXPECT_NEAR(estimate, truth, 0.2 * truth);
    }
  }
}

TEST(DenoisePoints, MovesNoisyPointsOntoTheirFacesAndKeepsEdges) {
  const TopoDS_Shape shapes[] = {cad::test::makeBox(1, 1, 1), cad::test::makeCylinderWithHole()};
  for (const TopoDS_Shape& shape : shapes) {
    for (double share : {0.005, 0.01}) {
      const Sample s = sampled(shape, share);
      const std::vector<bool> near_edge = nearEdge(s);
      const PointCloud noisy = withTrueNormals(s);
      const normals::DenoisedCloud denoised = normals::denoisePoints(noisy, normals::estimateNoise(noisy), kVoxel);
      ASSERT_TRUE(denoised.report.applied);
      const auto [before, before_edge] = surfaceOffsetRms(noisy.points, s, near_edge);
      const auto [after, after_edge] = surfaceOffsetRms(denoised.cloud.points, s, near_edge);
      std::printf("%.1f %% noise: offset RMS %.5f -> %.5f, near edges %.5f -> %.5f; noise left %.5f\n", 100 * share,
                  before, after, before_edge, after_edge, denoised.report.noise_after);
      EXPECT_LT(after, 0.3 * before);
      EXPECT_LT(after_edge, 0.4 * before_edge);
      // What the later stages are told is left covers what is left.
      EXPECT_GT(denoised.report.noise_after, 0.8 * after);
    }
  }
}

// A plate 3 voxels thick at 0.5 % noise: both sides lie within each other's band (4 sigma), and
// only the normals' signs tell them apart. Were the sides mixed, the points would be pulled
// toward the mid-plane, 1.5 voxels from either face, more than the noise.
TEST(DenoisePoints, KeepsTheTwoSidesOfAThinWall) {
  const Sample s = sampled(cad::test::makeBox(1, 1, 0.02), 0.005);
  const std::vector<bool> near_edge = nearEdge(s);
  const PointCloud noisy = withTrueNormals(s);
  const normals::DenoisedCloud denoised = normals::denoisePoints(noisy, normals::estimateNoise(noisy), kVoxel);
  ASSERT_TRUE(denoised.report.applied);
  const double before = surfaceOffsetRms(noisy.points, s, near_edge).first;
  const double after = surfaceOffsetRms(denoised.cloud.points, s, near_edge).first;
  std::printf("thin plate: offset RMS %.5f -> %.5f\n", before, after);
  EXPECT_LT(after, 0.4 * before);
}

TEST(DenoisePoints, LeavesACleanCloudAsItIs) {
  const PointCloud clean = withTrueNormals(sampled(cad::test::makeCylinderWithHole(), 0));
  const normals::DenoisedCloud denoised = normals::denoisePoints(clean, normals::estimateNoise(clean), kVoxel);
  EXPECT_FALSE(denoised.report.applied);
  EXPECT_EQ(denoised.cloud.points, clean.points);
}

// A bare noisy cloud as reconstruct prepares it: denoised, its normals estimated on the
// denoised points and still facing out.
TEST(PrepareCloud, BareNoisyCloudIsDenoisedAndOriented) {
  const Sample s = sampled(cad::test::makeBox(1, 1, 1), 0.01);
  normals::PrepareOptions options;
  options.voxel = kVoxel;
  const normals::PreparedCloud prepared = normals::prepareCloud(s.bare, options);
  EXPECT_EQ(prepared.normals, "estimated");
  EXPECT_TRUE(prepared.denoise.applied);
  // Signs where the direction is right (within 45 degrees): a normal that took the other
  // face's direction at an edge has no meaningful sign.
  const double flipped = normals::normalAccuracy(s.bare.points, prepared.cloud.normals, s.true_normals, 0).flipped_share;
  const double first =
      normals::normalAccuracy(s.bare.points, normals::estimateNormals(s.bare).normals, s.true_normals, 0).flipped_share;
  std::printf("flipped: %.4f (estimated on the noisy points: %.4f)\n", flipped, first);
  EXPECT_LT(flipped, 0.002);
}

// A bare plate 3.6 voxels thick at 0.5 % noise: the noise estimate's neighbourhoods straddle
// both sides until the estimated normals' signs part them. Read bare, half the wall counted as
// noise (measured: 4.6 times the noise put in; 3.6 voxels for 1.0 on synthetic 110000, a plate
// 5.6 voxels thick), and every tolerance after it took both sides for one surface.
TEST(PrepareCloud, BareThinPlateNoiseIsReadOnEachSide) {
  const Sample s = sampled(cad::test::makeBox(1, 0.55, 0.02), 0.005);
  normals::PrepareOptions options;
  options.voxel = kVoxel;
  const normals::PreparedCloud prepared = normals::prepareCloud(s.bare, options);
  const double put_in = 0.005 * test::kCanonicalDiagonal;
  std::printf("thin plate: noise %.5f (bare points alone %.5f) for %.5f put in\n", prepared.denoise.noise_before,
              normals::estimateNoise(s.bare), put_in);
  EXPECT_TRUE(prepared.denoise.applied);
  EXPECT_NEAR(prepared.denoise.noise_before / put_in, 1.0, 0.25);
}

}  // namespace
}  // namespace nvd
