// The per-cell cascade (fit/cells/fit_cell.h) on the shapes CAD parts are made of, especially the
// thin ones where a simpler type comes close: a fillet ring (a quarter tube of small minor
// radius around a large circle, which a sphere or a plane approximates within a voxel), a
// narrow 45-degree cone band (a sphere fits it within 1e-4), and curve cells (the wedge
// outside a convex edge). Also: a cell holding two planes goes to the RANSAC fallback and
// yields both, as does a denoised noisy cell over a plane and the cylinder it is tangent to.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "fit/cells/fit_cell.h"
#include "fit/primitives/fit_plane.h"
#include "fit/primitives/fit_torus.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {
namespace {

FitPoints sampleSurface(const Surface& s, double u0, double u1, double v0, double v1, int n, double noise,
                        uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> G(0, 1);
  FitPoints fp;
  for (int i = 0; i < n; ++i) {
    const double u = u0 + (u1 - u0) * U(rng), v = v0 + (v1 - v0) * U(rng);
    const Vec3d p = surfacePoint(s, u, v);
    const Vec3d nrm = surfaceNormal(s, p) * (U(rng) < 0.5 ? -1.0 : 1.0);
    fp.points.push_back(p + noise * Vec3d(G(rng), G(rng), G(rng)));
    fp.normals.push_back(nrm);
  }
  return fp;
}

Surface frame(SurfaceType type, const Vec3d& location, const Vec3d& axis) {
  Surface s;
  s.type = type;
  s.location = location;
  s.axis = axis.normalized();
  s.x_direction = Vec3d::UnitX();
  orthonormalizeFrame(s);
  return s;
}

FitTolerances tolerances256() {
  FitTolerances t;
  t.voxel = 2.0 / 255;
  return t;
}

TEST(BestSurface, ThinFilletRingIsATorus) {
  // The shipped flange's outer fillet: R = 0.539, r = 0.0149 (two voxels at R = 256).
  Surface torus = frame(SurfaceType::Torus, Vec3d(0, 0, 0.1), Vec3d(0.1, 0.05, 1));
  torus.radius = 0.5387;
  torus.minor_radius = 0.0149;
  const FitPoints fp = sampleSurface(torus, 0, 2 * M_PI, 0, M_PI / 2, 600, 0.0, 1);
  const auto direct = fitTorus(fp);
  ASSERT_TRUE(direct);
  const double direct_error = meanSurfaceDistance(*direct, fp.points);
  std::printf("thin fillet ring: torus R %.4f r %.4f, mean error %.2e\n", direct->radius, direct->minor_radius, direct_error);
  EXPECT_LT(direct_error, 1e-5);
  const auto best = bestSurface(fp, tolerances256().slack());
  ASSERT_TRUE(best);
  EXPECT_EQ(best->surface.type, SurfaceType::Torus);
  EXPECT_NEAR(best->surface.minor_radius, 0.0149, 1e-4);
}

TEST(BestSurface, NarrowConeBandIsACone) {
  Surface cone = frame(SurfaceType::Cone, Vec3d(0, 0, -0.3), Vec3d(0, 0, 1));
  cone.semi_angle = M_PI / 4;
  // A band 0.03 wide at radius ~0.4 (a chamfer around a flange).
  const FitPoints fp = sampleSurface(cone, 0, 2 * M_PI, 0.56, 0.60, 500, 0.0, 2);
  const auto best = bestSurface(fp, tolerances256().slack());
  ASSERT_TRUE(best);
  EXPECT_EQ(best->surface.type, SurfaceType::Cone) << surfaceTypeName(best->surface.type);
  EXPECT_NEAR(best->surface.semi_angle, M_PI / 4, 1e-3);
}

TEST(BestSurface, PlaneBeatsAHugeCylinderOnNoisyData) {
  const Surface plane = frame(SurfaceType::Plane, Vec3d(0.1, 0, 0), Vec3d(0.2, 1, 0.1));
  const FitPoints fp = sampleSurface(plane, -0.2, 0.2, -0.2, 0.2, 800, 0.008, 3);
  FitTolerances t = tolerances256();
  t.noise = 0.008;
  const auto best = bestSurface(fp, t.slack());
  ASSERT_TRUE(best);
  EXPECT_EQ(best->surface.type, SurfaceType::Plane) << surfaceTypeName(best->surface.type);
}

TEST(FitCell, TwoPlanesInOneCellGoToRansacAndYieldBoth) {
  const FitTolerances t = tolerances256();
  const Surface a = frame(SurfaceType::Plane, Vec3d(0, 0, 0), Vec3d(0, 0, 1));
  const Surface b = frame(SurfaceType::Plane, Vec3d(0.2, 0, 0), Vec3d(1, 0, 0));
  FitPoints fp = sampleSurface(a, -0.2, 0.2, -0.2, 0.2, 1500, 0.0, 4);
  const FitPoints fb = sampleSurface(b, -0.2, 0.2, 0.0, 0.3, 1500, 0.0, 5);
  // Projected nodes only: keep the points on a quarter-voxel lattice so they look like nodes.
  fp.points.insert(fp.points.end(), fb.points.begin(), fb.points.end());
  fp.normals.insert(fp.normals.end(), fb.normals.begin(), fb.normals.end());
  const CellFit fit = fitCell(fp, fp.size(), 1.0, t, 7);
  ASSERT_EQ(fit.kind, CellKind::Surface);
  EXPECT_TRUE(fit.ransac);
  ASSERT_EQ(fit.surfaces.size(), 2u);
  for (const auto& s : fit.surfaces) {
    EXPECT_EQ(s.surface.type, SurfaceType::Plane);
    EXPECT_GT(s.members.size(), 1200u);
    EXPECT_GT(std::max(std::abs(s.surface.axis.z()), std::abs(s.surface.axis.x())), 0.999);
  }
}

TEST(FitCell, DenoisedCellOfTwoFacesIsSplit) {
  // One cell over a slot's flat side and its round end (a plane tangent to a half cylinder),
  // as a noisy boundary leaves it. The input's noise is 1 % of the diagonal; the denoised
  // points keep a fifth of it. One cone bends through both faces well within surface()'s
  // 2 sigma, but not within what the denoised points of one face show (cellSurface()); and
  // RANSAC at the input's 3 sigma lets a cone through both win again (ransacInlier()).
  FitTolerances t = tolerances256();
  t.noise = 0.016;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  std::normal_distribution<double> G(0, 0.2 * t.noise);
  FitPoints fp;
  for (int i = 0; i < 3000; ++i) {
    const double z = -0.06 + 0.12 * U(rng);
    Vec3d p, n;
    if (i % 2 == 0) {
      p = Vec3d(-0.3 + 0.6 * U(rng), 0.2, z);
      n = Vec3d::UnitY();
    } else {
      const double a = M_PI * (U(rng) - 0.5);
      n = Vec3d(std::cos(a), std::sin(a), 0);
      p = Vec3d(0.3, 0, z) + 0.2 * n;
    }
    fp.points.push_back(p + Vec3d(G(rng), G(rng), G(rng)));
    fp.normals.push_back(n);
  }
  const CellFit one = fitCell(fp, fp.size(), 1.0, t, 7);
  ASSERT_EQ(one.surfaces.size(), 1u);
  EXPECT_FALSE(one.ransac);
  EXPECT_GT(one.error, 0.4 * t.noise);
  EXPECT_LE(one.error, t.surface());
  t.denoised = true;
  const CellFit split = fitCell(fp, fp.size(), 1.0, t, 7);
  EXPECT_TRUE(split.ransac);
  std::map<SurfaceType, int> types;
  for (const auto& s : split.surfaces) ++types[s.surface.type];
  std::printf("slot cell: one %s (error %.4f); split into", surfaceTypeName(one.surfaces[0].surface.type), one.error);
  for (const auto& s : split.surfaces) std::printf(" %s (%zu points, r %.3f)", surfaceTypeName(s.surface.type), s.members.size(), s.surface.radius);
  std::printf("\n");
  EXPECT_EQ(types[SurfaceType::Plane], 1);
  EXPECT_EQ(types[SurfaceType::Cylinder], 1);
  for (const auto& s : split.surfaces) {
    if (s.surface.type == SurfaceType::Cylinder) {
      EXPECT_NEAR(s.surface.radius, 0.2, 0.01);
    }
  }
}

TEST(FitCell, CurveCellMustBeOneSided) {
  // Points along a circle of radius 0.3, blurred by half a voxel: a curve when the cell's
  // nodes are one-sided (a wedge), never when they wrap a surface (a thin face's cell).
  const FitTolerances t = tolerances256();
  std::mt19937 rng(8);
  std::normal_distribution<double> G(0, 0.5 * t.voxel);
  FitPoints fp;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * M_PI * i / 400;
    fp.points.push_back(Vec3d(0.3 * std::cos(a), 0.3 * std::sin(a), 0.1) + Vec3d(G(rng), G(rng), G(rng)));
    fp.normals.push_back(Vec3d(std::cos(a), std::sin(a), 0));
  }
  const CellFit curve = fitCell(fp, fp.size(), 0.0, t, 1);
  ASSERT_EQ(curve.kind, CellKind::Curve);
  EXPECT_EQ(curve.curve.type, CurveType::Circle);
  EXPECT_NEAR(curve.curve.radius, 0.3, 0.002);
  EXPECT_TRUE(curve.curve.closed());
  const CellFit face = fitCell(fp, fp.size(), 0.9, t, 1);
  EXPECT_NE(face.kind, CellKind::Curve);
}

TEST(FitCell, VertexCell) {
  const FitTolerances t = tolerances256();
  FitPoints fp;
  for (int i = 0; i < 30; ++i) {
    fp.points.push_back(Vec3d(0.2, 0.1, -0.3) + 0.3 * t.voxel * Vec3d(std::cos(i), std::sin(i), std::cos(2 * i)));
    fp.normals.push_back(Vec3d::UnitZ());
  }
  const CellFit v = fitCell(fp, fp.size(), 0.0, t, 1);
  ASSERT_EQ(v.kind, CellKind::Vertex);
  EXPECT_LT((v.vertex - Vec3d(0.2, 0.1, -0.3)).norm(), t.voxel);
}

}  // namespace
}  // namespace nvd::fit
