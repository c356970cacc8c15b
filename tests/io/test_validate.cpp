// Validation classes and the canonical frame.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/canonical.h"
#include "io/readers.h"
#include "io/validate.h"
#include "io_test_util.h"

namespace nvd::io {
namespace {

using test::expectError;
using test::ScratchDir;

// n points on the surface of the box [0,a]x[0,b]x[0,c] (deterministic), outward normals.
PointCloud boxSurface(size_t n, float a, float b, float c) {
  PointCloud cloud;
  for (size_t i = 0; i < n; ++i) {
    const float u = float((i * 7919) % 1000) / 999.0f, v = float((i * 104729) % 997) / 996.0f;
    switch (i % 6) {
      case 0: cloud.points.emplace_back(0, u * b, v * c), cloud.normals.emplace_back(-1, 0, 0); break;
      case 1: cloud.points.emplace_back(a, u * b, v * c), cloud.normals.emplace_back(2, 0, 0); break;
      case 2: cloud.points.emplace_back(u * a, 0, v * c), cloud.normals.emplace_back(0, -1, 0); break;
      case 3: cloud.points.emplace_back(u * a, b, v * c), cloud.normals.emplace_back(0, 1, 0); break;
      case 4: cloud.points.emplace_back(u * a, v * b, 0), cloud.normals.emplace_back(0, 0, -1); break;
      default: cloud.points.emplace_back(u * a, v * b, c), cloud.normals.emplace_back(0, 0, 1); break;
    }
  }
  return cloud;
}

TEST(IoExtent, PcaSpreadOfAKnownSet) {
  // Eight corners of a 2x4x6 box: the principal standard deviations are 3, 2, 1.
  std::vector<Vec3f> corners;
  for (int i = 0; i < 8; ++i) corners.emplace_back(2.0f * float(i & 1), 4.0f * float((i >> 1) & 1), 6.0f * float(i >> 2));
  const ShapeExtent e = measureExtent(corners);
  EXPECT_NEAR(e.spread[0], 3.0, 1e-9);
  EXPECT_NEAR(e.spread[1], 2.0, 1e-9);
  EXPECT_NEAR(e.spread[2], 1.0, 1e-9);
  EXPECT_NEAR(std::abs(e.axes[0].z()), 1.0, 1e-9);
  EXPECT_NEAR(e.diagonal(), std::sqrt(4.0 + 16.0 + 36.0), 1e-9);
}

TEST(IoCanonical, PointCloudGoesToDiagonal16AtOriginAndBack) {
  ScratchDir dir;
  const PointCloud user = boxSurface(600, 30.0f, 40.0f, 120.0f);
  const std::string path = dir.file("box.ply");
  writePointCloud(path, user);
  CanonicalFrame frame;
  const PointCloud canonical = loadPointCloudCanonical(path, &frame);
  ASSERT_EQ(canonical.size(), 600u);
  const double diagonal = std::sqrt(30.0 * 30 + 40 * 40 + 120 * 120);
  EXPECT_NEAR(frame.scale, 1.6 / diagonal, 1e-9);
  EXPECT_NEAR((frame.center - Vec3d(15, 20, 60)).norm(), 0.0, 1e-4);
  BoundingBox box;
  for (const auto& p : canonical.points) box.extend(p.cast<double>());
  EXPECT_NEAR(box.diagonal(), 1.6, 1e-5);
  EXPECT_NEAR(box.center().norm(), 0.0, 1e-6);
  EXPECT_NEAR((frame.toUser(canonical.points[7].cast<double>()) - user.points[7].cast<double>()).norm(), 0.0, 1e-4);
  ASSERT_TRUE(canonical.hasNormals());
  EXPECT_EQ(canonical.normals[1], Vec3f(1, 0, 0));  // (2,0,0) rescaled to unit length
}

TEST(IoCanonical, MeshFrame) {
  ScratchDir dir;
  TriangleMesh tetra;
  tetra.vertices = {{10, 10, 10}, {14, 10, 10}, {10, 13, 10}, {10, 10, 22}};
  tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  writeMesh(dir.file("t.off"), tetra);
  CanonicalFrame frame;
  const TriangleMesh m = loadMeshCanonical(dir.file("t.off"), &frame);
  EXPECT_NEAR(frame.scale, 1.6 / 13.0, 1e-9);
  EXPECT_NEAR((m.vertices[3] - Vec3f(-0.8f * 4 / 13, -0.8f * 3 / 13, 0.8f * 12 / 13)).norm(), 0.0, 1e-6);
}

TEST(IoCanonical, AllZeroNormalsAreDroppedMixedZeroIsAnError) {
  ScratchDir dir;
  PointCloud c = boxSurface(200, 1, 2, 3);
  for (auto& n : c.normals) n.setZero();
  writePointCloud(dir.file("zero.ply"), c);
  EXPECT_FALSE(loadPointCloudCanonical(dir.file("zero.ply"), nullptr).hasNormals());
  c.normals[0] = Vec3f(0, 0, 1);
  writePointCloud(dir.file("mixed.ply"), c);
  expectError([&] { loadPointCloudCanonical(dir.file("mixed.ply"), nullptr); }, dir.file("mixed.ply"),
              "normal 1 has zero length");
}

TEST(IoValidate, EachBadInputClass) {
  ScratchDir dir;
  auto load = [](const std::string& p) { return [p] { loadPointCloudCanonical(p, nullptr); }; };

  writePointCloud(dir.file("few.xyz"), boxSurface(99, 1, 1, 1));
  expectError(load(dir.file("few.xyz")), dir.file("few.xyz"), "has only 99 points; at least 100");
  EXPECT_NO_THROW(loadPointCloudCanonical((writePointCloud(dir.file("enough.xyz"), boxSurface(100, 1, 1, 1)),
                                           dir.file("enough.xyz")), nullptr));

  PointCloud nan = boxSurface(300, 1, 1, 1);
  nan.points[42].y() = std::numeric_limits<float>::quiet_NaN();
  writePointCloud(dir.file("nan.ply"), nan);
  expectError(load(dir.file("nan.ply")), dir.file("nan.ply"), "point 42 has a NaN/Inf coordinate");
  test::writeBytes(dir.file("inf.xyz"), std::string("1 2 inf\n") + [] {
    std::string s;
    for (int i = 0; i < 120; ++i) s += std::to_string(i) + " " + std::to_string(i * i % 17) + " 3\n";
    return s;
  }());
  expectError(load(dir.file("inf.xyz")), dir.file("inf.xyz"), "point 0 has a NaN/Inf coordinate");

  PointCloud same;
  for (int i = 0; i < 200; ++i) same.points.emplace_back(1.5f, -2.0f, 1e4f);
  writePointCloud(dir.file("same.ply"), same);
  expectError(load(dir.file("same.ply")), dir.file("same.ply"), "are coincident");

  PointCloud line;
  for (int i = 0; i < 200; ++i) line.points.emplace_back(100.0f + 0.3f * float(i), 50.0f - 0.2f * float(i), 7.0f + 0.1f * float(i));
  writePointCloud(dir.file("line.ply"), line);
  expectError(load(dir.file("line.ply")), dir.file("line.ply"), "are collinear");

  // A tilted plane far from the origin: float rounding must not make it look 3D.
  PointCloud plane;
  for (int i = 0; i < 400; ++i) {
    const Vec3d p = Vec3d(1000, 2000, -500) + double(i % 20) * Vec3d(0.6, 0.8, 0) + double(i / 20) * Vec3d(0, 0.28, 0.96);
    plane.points.push_back(p.cast<float>());
  }
  writePointCloud(dir.file("plane.ply"), plane);
  expectError(load(dir.file("plane.ply")), dir.file("plane.ply"), "are coplanar");

  // A thin plate (1 of 200 thickness) is a legitimate part.
  writePointCloud(dir.file("plate.ply"), boxSurface(2000, 200, 150, 1));
  EXPECT_NO_THROW(loadPointCloudCanonical(dir.file("plate.ply"), nullptr));

  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  writeMesh(dir.file("flat.obj"), flat);
  expectError([&] { loadMeshCanonical(dir.file("flat.obj"), nullptr); }, dir.file("flat.obj"), "are coplanar");
  TriangleMesh bad = flat;
  bad.triangles.push_back({0, 1, 9});
  expectError([&] { validateMesh(bad, "memory mesh"); }, "memory mesh", "face index out of range");
  bad.triangles.clear();
  expectError([&] { validateMesh(bad, "memory mesh"); }, "memory mesh", "has no triangles");
}

}  // namespace
}  // namespace nvd::io
