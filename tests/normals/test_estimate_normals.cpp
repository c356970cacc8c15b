// Normals estimated from bare clouds of CAD parts (10k Poisson-disk points, as nvd gt samples
// them) against the parts' true normals: the angle error over all points and within two
// voxels (R = 256) of an edge, and the sign. Parts: a cube (sharp edges only), a cylinder with
// a coaxial hole (curved faces, an inner face whose outside is the hole) and a box with every
// edge filleted (tangent joints); clean and with Gaussian noise of 0.5 % of the diagonal.
// The bounds are a small margin over what the estimate measured (printed with each check),
// and PCA of the same neighbourhoods, the estimate this replaces, is checked to fail them at
// edges, so the test sees the difference sharpness makes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../cad/cad_test_shapes.h"
#include "noisy_cad_cloud.h"
#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "core/error.h"
#include "core/grid.h"
#include "core/kd_tree.h"
#include "normals/estimate_normals.h"
#include "normals/local_planes.h"
#include "normals/normal_accuracy.h"

namespace nvd {
namespace {

const double kEdgeDistance = 2 * gridSpacing(256);
using test::Sample;
using test::sampled;

// Plain PCA over the same k nearest neighbours: what the UDF's disks used for a bare cloud.
std::vector<Vec3f> pcaNormals(const PointCloud& cloud, int k) {
  const KdTree tree(cloud.points);
  const auto neighbours = normals::nearestNeighbours(tree, cloud.points, k);
  std::vector<Vec3f> out;
  for (const auto& plane : normals::localPlanes(cloud.points, neighbours, k)) out.push_back(plane.normal.cast<float>());
  return out;
}

// Degrees; edge_p95 < 0: not checked (under noise a point within two voxels of an edge may
// take the other face's normal, and the 95th percentile is then near 90 whatever the method).
struct Bounds {
  double median, p95, edge_median, edge_p95, flipped;
  bool has_edges = true;
};

normals::NormalAccuracy check(const char* name, const Sample& s, const Bounds& b) {
  const normals::CloudNormals estimated = normals::estimateNormals(s.bare);
  const auto a = normals::normalAccuracy(s.bare.points, estimated.normals, s.true_normals, kEdgeDistance);
  std::printf("%s: k %d, median %.2f p95 %.2f, edge (%zu points) median %.2f p95 %.2f, flipped %.5f, %zu signs from "
              "the outside\n",
              name, estimated.estimate.neighbours, a.median_degrees, a.p95_degrees, a.edge_points,
              a.edge_median_degrees, a.edge_p95_degrees, a.flipped_share, estimated.estimate.oriented_by_outside);
  EXPECT_TRUE(estimated.estimate.encloses_volume) << name;
  if (b.has_edges) {
    EXPECT_GT(a.edge_points, 100u) << name;
  } else {
    EXPECT_EQ(a.edge_points, 0u) << name;
  }
  EXPECT_LE(a.median_degrees, b.median) << name;
  EXPECT_LE(a.p95_degrees, b.p95) << name;
  EXPECT_LE(a.edge_median_degrees, b.edge_median) << name;
  if (b.edge_p95 >= 0) EXPECT_LE(a.edge_p95_degrees, b.edge_p95) << name;
  EXPECT_LE(a.flipped_share, b.flipped) << name;
  return a;
}

TEST(EstimateNormals, CubeIsSharpAtEdgesAndOutward) {
  const Sample s = sampled(cad::test::makeBox(1, 1, 1), 0);
  const auto a = check("cube", s, {0.05, 0.6, 0.1, 3.0, 0.0});
  const auto pca = normals::normalAccuracy(s.bare.points, pcaNormals(s.bare, 16), s.true_normals, kEdgeDistance);
  std::printf("cube, plain PCA: edge median %.2f p95 %.2f\n", pca.edge_median_degrees, pca.edge_p95_degrees);
  EXPECT_GT(pca.edge_p95_degrees, 3 * a.edge_p95_degrees);
}

TEST(EstimateNormals, CylinderWithHoleFacesTheHole) {
  check("cylinder with a hole", sampled(cad::test::makeCylinderWithHole(), 0), {0.5, 6.0, 1.0, 12.0, 0.0});
}

TEST(EstimateNormals, FilletedBoxFollowsTangentJoints) {
  check("filleted box", sampled(cad::test::makeFilletedBox(1, 0.15), 0), {0.6, 12.0, 0, 0, 0.0, false});
}

TEST(EstimateNormals, NoisyCloudsStayOriented) {
  check("cube, 0.5 % noise", sampled(cad::test::makeBox(1, 1, 1), 0.005), {3.5, 16, 12, -1, 0.0005});
  check("cylinder with a hole, 0.5 % noise", sampled(cad::test::makeCylinderWithHole(), 0.005), {3.5, 16, 12, -1, 0.0005});
  check("filleted box, 0.5 % noise", sampled(cad::test::makeFilletedBox(1, 0.15), 0.005),
        {3.5, 10, 0, 0, 0.0005, false});
}

TEST(EstimateNormals, OpenSheetIsConsistentAndSaysSo) {
  PointCloud sheet;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  for (int i = 0; i < 3000; ++i) sheet.points.push_back(Vec3f(u(rng), u(rng), 0.02f * u(rng) * u(rng)));
  const normals::CloudNormals n = normals::estimateNormals(sheet);
  EXPECT_FALSE(n.estimate.encloses_volume);
  size_t up = 0;
  for (const Vec3f& v : n.normals) up += v.z() > 0.9f;
  EXPECT_TRUE(up == n.normals.size() || up == 0) << up << " of " << n.normals.size() << " point up";
}

TEST(EstimateNormals, TooFewPointsIsAnError) {
  PointCloud three;
  three.points = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0)};
  EXPECT_THROW(normals::estimateNormals(three), Error);
}

}  // namespace
}  // namespace nvd
