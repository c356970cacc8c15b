// Ground truth per primitive: faces on one surface and edges on one curve merged
// (cad/merge_same_surfaces.h), against the per-face ground truth of the same shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cad/ground_truth.h"
#include "cad/merge_same_surfaces.h"
#include "cad/poisson_points.h"
#include "cad/same_geometry.h"
#include "cad/sample_curve.h"
#include "cad/sample_surface.h"
#include "cad/voronoi_labels.h"
#include "cad_test_shapes.h"

using namespace nvd;
using namespace nvd::cad;

namespace {

int countType(const GroundTruth& gt, SurfaceType t) {
  int n = 0;
  for (const auto& s : gt.surfaces) n += s.type == t;
  return n;
}

GroundTruth perPrimitive(const TopoDS_Shape& shape) {
  return extractGroundTruth(shape, nullptr, GtPrimitives::PerPrimitive);
}

}  // namespace

TEST(CadMergeSameSurfaces, SplitCylinderIsOneCylinderTwoPlanesTwoCircles) {
  const GroundTruth faces = extractGroundTruth(test::makeSplitCylinder());
  // The file's faces: 2 half cylinders, 4 half disks; 4 arcs, 2 lines between the halves,
  // 4 radii between the half disks (each half solid has its axis as an edge, so a diameter
  // is two radii); corners at the 4 arc ends and the 2 disk centres.
  EXPECT_EQ(faces.surfaces.size(), 6u);
  EXPECT_EQ(faces.curves.size(), 10u);
  EXPECT_EQ(faces.corners.size(), 6u);

  const GroundTruth gt = perPrimitive(test::makeSplitCylinder());
  ASSERT_EQ(gt.surfaces.size(), 3u);
  EXPECT_EQ(countType(gt, SurfaceType::Cylinder), 1);
  EXPECT_EQ(countType(gt, SurfaceType::Plane), 2);
  EXPECT_EQ(gt.faceCount(), 6u);
  for (const auto& s : gt.surfaces) EXPECT_EQ(s.faces.size(), 2u);
  ASSERT_EQ(gt.curves.size(), 2u);
  for (const auto& c : gt.curves) {
    EXPECT_EQ(c.type, CurveType::Circle);
    EXPECT_EQ(c.edges.size(), 2u);
    EXPECT_TRUE(c.closed);
    EXPECT_NEAR(c.length, 2 * M_PI * gt.frame.scale, 1e-7);
    EXPECT_EQ(c.surfaces.size(), 2u);
  }
  EXPECT_EQ(gt.inner_edges, 6);
  EXPECT_EQ(gt.corners.size(), 0u);
  EXPECT_EQ(gt.feCount(), 4u);
  EXPECT_EQ(gt.evCount(), 0u);
  // The same counts as the cylinder a CAD system keeps in one face.
  const GroundTruth whole = extractGroundTruth(test::makeCylinder(1.0, 1.5));
  EXPECT_EQ(whole.surfaces.size(), gt.surfaces.size());
  EXPECT_EQ(whole.curves.size(), gt.curves.size());
  EXPECT_EQ(whole.feCount(), gt.feCount());
}

TEST(CadMergeSameSurfaces, BoxWithSplitTopIsSixPlanesTwelveLinesEightCorners) {
  const GroundTruth faces = extractGroundTruth(test::makeBoxWithSplitTop());
  // The splitting edge is a curve between the two top halves; its ends split two top
  // edges into two each, so 7 faces, 15 edges, 10 corners.
  EXPECT_EQ(faces.surfaces.size(), 7u);
  EXPECT_EQ(faces.curves.size(), 15u);
  EXPECT_EQ(faces.corners.size(), 10u);

  const GroundTruth gt = perPrimitive(test::makeBoxWithSplitTop());
  EXPECT_EQ(gt.surfaces.size(), 6u);
  EXPECT_EQ(gt.faceCount(), 7u);
  ASSERT_EQ(gt.curves.size(), 12u);
  EXPECT_EQ(gt.inner_edges, 1);
  EXPECT_EQ(gt.corners.size(), 8u);
  EXPECT_EQ(gt.feCount(), 24u);
  EXPECT_EQ(gt.evCount(), 24u);
  double total = 0;
  for (size_t c = 0; c < gt.curves.size(); ++c) {
    EXPECT_EQ(gt.curve_corners[c].size(), 2u);
    EXPECT_FALSE(gt.curves[c].closed);
    total += gt.curves[c].length;
    // A merged line runs between the box's corners, not the split points at x = 1.
    EXPECT_NEAR(gt.curves[c].length, (gt.curves[c].end - gt.curves[c].start).norm(), 1e-9);
  }
  EXPECT_NEAR(total, 4 * (2 + 1 + 1) * gt.frame.scale, 1e-7);
  for (const auto& v : gt.corners) EXPECT_NEAR(v.position.norm(), 0.8, 1e-7);
}

TEST(CadMergeSameSurfaces, DisjointFacesOnOnePlaneAreOneSurface) {
  const GroundTruth faces = extractGroundTruth(test::makeSlottedBlock());
  const GroundTruth gt = perPrimitive(test::makeSlottedBlock());
  // The two top faces either side of the slot; nothing else lies on a shared plane.
  EXPECT_EQ(gt.surfaces.size() + 1, faces.surfaces.size());
  EXPECT_EQ(gt.inner_edges, 0);
  int two_faces = 0;
  for (const auto& s : gt.surfaces) two_faces += s.faces.size() == 2;
  EXPECT_EQ(two_faces, 1);
  // The top's front edges either side of the slot lie on one line between the same two
  // planes (the merged top and the U-shaped front), so they are one open curve; the back's too.
  EXPECT_EQ(gt.curves.size() + 2, faces.curves.size());
  int two_edges = 0;
  for (const auto& c : gt.curves)
    if (c.edges.size() == 2) {
      ++two_edges;
      EXPECT_FALSE(c.closed);
      EXPECT_NEAR(c.length, 2 * gt.frame.scale, 1e-9);
    }
  EXPECT_EQ(two_edges, 2);
  // Their ends at the slot still meet the slot's edges: the corners stay.
  EXPECT_EQ(gt.corners.size(), faces.corners.size());
}

TEST(CadMergeSameSurfaces, PlainBoxIsUnchanged) {
  const GroundTruth faces = extractGroundTruth(test::makeBox(2, 3, 4));
  const GroundTruth gt = mergeSameSurfaces(faces);
  ASSERT_EQ(gt.surfaces.size(), faces.surfaces.size());
  ASSERT_EQ(gt.curves.size(), faces.curves.size());
  ASSERT_EQ(gt.corners.size(), faces.corners.size());
  EXPECT_EQ(gt.surface_curves, faces.surface_curves);
  EXPECT_EQ(gt.curve_corners, faces.curve_corners);
  for (size_t c = 0; c < gt.curves.size(); ++c) {
    EXPECT_EQ(gt.curves[c].surfaces, faces.curves[c].surfaces);
    EXPECT_EQ(gt.curves[c].start, faces.curves[c].start);
    EXPECT_EQ(gt.curves[c].end, faces.curves[c].end);
    EXPECT_EQ(gt.curves[c].length, faces.curves[c].length);
  }
  for (size_t v = 0; v < gt.corners.size(); ++v) EXPECT_EQ(gt.corners[v].position, faces.corners[v].position);
  EXPECT_EQ(gt.inner_edges, 0);
}

TEST(CadMergeSameSurfaces, SamplesAreThePerFaceSamplesRelabelled) {
  const GroundTruth faces = extractGroundTruth(test::makeSplitCylinder());
  const GroundTruth gt = mergeSameSurfaces(faces);
  const PrimitiveSamples a = sampleSurfaces(faces, 2000.0, 5), b = sampleSurfaces(gt, 2000.0, 5);
  ASSERT_EQ(a.size(), b.size());
  std::set<std::array<double, 3>> pa, pb;
  for (size_t i = 0; i < a.size(); ++i) pa.insert({a.points[i].x(), a.points[i].y(), a.points[i].z()});
  for (size_t i = 0; i < b.size(); ++i) {
    pb.insert({b.points[i].x(), b.points[i].y(), b.points[i].z()});
    ASSERT_GE(b.primitive[i], 0);
    ASSERT_LT(b.primitive[i], 3);
    // Every point lies on the surface its merged index names.
    const GtSurface& s = gt.surfaces[b.primitive[i]];
    const Vec3d d = b.points[i] - s.location;
    const double err = s.type == SurfaceType::Plane ? std::abs(d.dot(s.axis))
                                                    : std::abs((d - d.dot(s.axis) * s.axis).norm() - s.radius);
    EXPECT_LT(err, 1e-9);
  }
  EXPECT_EQ(pa, pb);
  // Curves: the two circles' samples are their arcs' samples, about 1000 per unit length.
  const PrimitiveSamples curves = sampleCurves(gt, 1000.0);
  std::vector<size_t> per_curve(gt.curves.size(), 0);
  for (int c : curves.primitive) ++per_curve.at(c);
  for (size_t c = 0; c < gt.curves.size(); ++c) EXPECT_NEAR(double(per_curve[c]), 1000.0 * gt.curves[c].length, 2.0);
  const PoissonPoints points = poissonDiskPoints(gt, 500, 3);
  for (int s : points.samples.primitive) EXPECT_LT(s, 3);
}

TEST(CadMergeSameSurfaces, VoronoiLabelsOfTheSplitCylinderAreTheWholeCylinders) {
  // Merged, the split cylinder's labels are those of the one-face cylinder: no boundary along
  // the lines between the halves, no corner cells. Per face, those lines add boundary nodes.
  const int r = 40;
  const VoronoiLabels whole = computeVoronoiLabels(extractGroundTruth(test::makeCylinder(1.0, 1.5)), r);
  const GroundTruth gt = perPrimitive(test::makeSplitCylinder());
  const VoronoiLabels merged = computeVoronoiLabels(gt, r);
  const VoronoiLabels split = computeVoronoiLabels(extractGroundTruth(test::makeSplitCylinder()), r);
  size_t differ_merged = 0, differ_split = 0, flagged = 0;
  for (size_t i = 0; i < whole.boundary.data.size(); ++i) {
    flagged += whole.boundary.data[i];
    differ_merged += whole.boundary.data[i] != merged.boundary.data[i];
    differ_split += whole.boundary.data[i] != split.boundary.data[i];
  }
  EXPECT_LE(differ_merged, flagged / 100);
  EXPECT_GT(differ_split, flagged / 20);
  std::set<int> ids(merged.nearest.data.begin(), merged.nearest.data.end());
  for (int id : ids) EXPECT_LT(id, gt.primitiveCount());
  EXPECT_EQ(gt.primitiveCount(), 5);
}

TEST(CadSameGeometry, ComparesTheSurfacesAsPointSets) {
  GtSurface plane;
  plane.type = SurfaceType::Plane;
  plane.location = {0, 0, 0.5};
  plane.axis = {0, 0, 1};
  GtSurface flipped = plane;
  flipped.axis = {0, 0, -1};
  flipped.location = {3, -2, 0.5};  // another point of the same plane
  EXPECT_TRUE(onSameSurface(plane, flipped));
  GtSurface offset = plane;
  offset.location.z() += 1e-3;
  EXPECT_FALSE(onSameSurface(plane, offset));

  GtSurface cone;
  cone.type = SurfaceType::Cone;
  cone.apex = {0, 0, 1};
  cone.axis = {0, 0, 1};
  cone.semi_angle = 0.3;
  cone.location = {0, 0, 0};
  cone.radius = std::tan(0.3);
  GtSurface same_cone = cone;  // its reference circle elsewhere on the axis
  same_cone.location = {0, 0, 0.5};
  same_cone.radius = 0.5 * std::tan(0.3);
  EXPECT_TRUE(onSameSurface(cone, same_cone));
  GtSurface steeper = cone;
  steeper.semi_angle = 0.31;
  EXPECT_FALSE(onSameSurface(cone, steeper));

  GtSurface cylinder;
  cylinder.type = SurfaceType::Cylinder;
  cylinder.radius = 0.4;
  GtSurface shifted = cylinder;
  shifted.location = {0, 0, 2};  // along its axis: the same cylinder
  EXPECT_TRUE(onSameSurface(cylinder, shifted));
  shifted.location = {0.01, 0, 2};
  EXPECT_FALSE(onSameSurface(cylinder, shifted));

  GtSurface bspline;
  bspline.type = SurfaceType::Other;
  EXPECT_FALSE(onSameSurface(bspline, bspline));
}

TEST(CadSameGeometry, ComparesTheCurvesAsPointSets) {
  GtCurve line;
  line.type = CurveType::Line;
  line.direction = {1, 0, 0};
  GtCurve further = line;
  further.location = {5, 0, 0};
  further.direction = {-1, 0, 0};
  EXPECT_TRUE(onSameCurve(line, further));
  further.location = {5, 1e-3, 0};
  EXPECT_FALSE(onSameCurve(line, further));

  GtCurve circle;
  circle.type = CurveType::Circle;
  circle.direction = {0, 0, 1};
  circle.radius = 0.5;
  GtCurve turned = circle;
  turned.direction = {0, 0, -1};
  turned.x_direction = {0, 1, 0};
  EXPECT_TRUE(onSameCurve(circle, turned));
  turned.radius = 0.51;
  EXPECT_FALSE(onSameCurve(circle, turned));
}
