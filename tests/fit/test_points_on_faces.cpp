// fit/brep/points_on_faces: the share of points within a distance of a shape's faces, on a box
// whose faces are known exactly.
#include <BRepPrimAPI_MakeBox.hxx>
#include <gtest/gtest.h>

#include <random>

#include "fit/brep/points_on_faces.h"

namespace nvd::fit {
namespace {

// Points on the faces of the box [0,2] x [0,1] x [0,1], pushed `offset` along the outward normal.
std::vector<Vec3f> boxSurfacePoints(int n, double offset, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3f> points;
  for (int i = 0; i < n; ++i) {
    const int face = i % 6, axis = face / 2;
    Vec3d p(2 * u(rng), u(rng), u(rng));
    const double extent = axis == 0 ? 2.0 : 1.0;
    p[axis] = face % 2 ? extent + offset : -offset;
    points.push_back(p.cast<float>());
  }
  return points;
}

TEST(PointsOnFaces, PointsOnTheFacesCountAndPointsOffThemDoNot) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(2, 1, 1).Shape();
  const double within = 0.01;
  EXPECT_DOUBLE_EQ(shareOfPointsOnFaces(box, boxSurfacePoints(3000, 0.0, 1), within), 1.0);
  EXPECT_DOUBLE_EQ(shareOfPointsOnFaces(box, boxSurfacePoints(3000, 0.5 * within, 2), within), 1.0);
  EXPECT_DOUBLE_EQ(shareOfPointsOnFaces(box, boxSurfacePoints(3000, 1.5 * within, 3), within), 0.0);
  // A third of the points off the faces (inside the box, 0.2 from every face).
  std::vector<Vec3f> mixed = boxSurfacePoints(2000, 0.0, 4);
  for (int i = 0; i < 1000; ++i) mixed.push_back(Vec3f(0.2f + 1.6f * float(i) / 1000.0f, 0.5f, 0.5f));
  EXPECT_NEAR(shareOfPointsOnFaces(box, mixed, within), 2.0 / 3.0, 1e-12);
}

TEST(PointsOnFaces, EmptyShapeAndNoPoints) {
  EXPECT_EQ(shareOfPointsOnFaces(TopoDS_Shape(), boxSurfacePoints(10, 0.0, 5), 0.01), 0.0);
  EXPECT_EQ(shareOfPointsOnFaces(BRepPrimAPI_MakeBox(1, 1, 1).Shape(), {}, 0.01), 1.0);
}

}  // namespace
}  // namespace nvd::fit
