#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "cad/ground_truth.h"
#include "cad/nearest_primitive_exact.h"
#include "cad/nearest_primitive_mesh.h"
#include "cad/voronoi_labels.h"
#include <BRepAlgoAPI_Cut.hxx>

#include "cad_test_shapes.h"

using namespace nvd;
using namespace nvd::cad;

namespace {

// The curve of a box whose two end points both satisfy `pred`.
int curveWhere(const GroundTruth& gt, const std::function<bool(const Vec3d&)>& pred) {
  for (size_t c = 0; c < gt.curves.size(); ++c)
    if (pred(gt.curves[c].start) && pred(gt.curves[c].end)) return int(c);
  return -1;
}

int planeWithNormal(const GroundTruth& gt, const Vec3d& outward, double h) {
  for (size_t s = 0; s < gt.surfaces.size(); ++s)
    if (std::abs(std::abs(gt.surfaces[s].axis.dot(outward)) - 1.0) < 1e-9 &&
        std::abs(gt.surfaces[s].location.dot(outward) - h) < 1e-9)
      return int(s);
  return -1;
}

}  // namespace

TEST(CadVoronoiLabels, BoxFacesEdgesCornersAndBoundary) {
  const GroundTruth gt = extractGroundTruth(test::makeBox(1, 1, 1));
  const int r = 33;  // node 16 is the origin, spacing 1/16
  const VoronoiLabels labels = computeVoronoiLabels(gt, r);
  const double h = 0.8 / std::sqrt(3.0);

  // Below the bottom face's centre: the face.
  EXPECT_EQ(labels.nearest.at(16, 16, 0), gt.surfaceId(planeWithNormal(gt, {0, 0, 1}, -h)));
  // Just inside the part near the +x face: that face.
  EXPECT_EQ(labels.nearest.at(23, 16, 17), gt.surfaceId(planeWithNormal(gt, {1, 0, 0}, h)));
  // Beyond the convex edge y=-h, z=-h: the foot is on the edge.
  const int edge = curveWhere(gt, [&](const Vec3d& p) { return std::abs(p.y() + h) < 1e-9 && std::abs(p.z() + h) < 1e-9; });
  ASSERT_GE(edge, 0);
  EXPECT_EQ(labels.nearest.at(16, 0, 0), gt.curveId(edge));
  EXPECT_EQ(labels.nearest.at(20, 2, 3), gt.curveId(edge));
  // The corner octant: the corner.
  int corner = -1;
  for (size_t v = 0; v < gt.corners.size(); ++v)
    if ((gt.corners[v].position - Vec3d(-h, -h, -h)).norm() < 1e-9) corner = int(v);
  ASSERT_GE(corner, 0);
  EXPECT_EQ(labels.nearest.at(0, 0, 0), gt.cornerId(corner));
  EXPECT_EQ(labels.nearest.at(2, 1, 3), gt.cornerId(corner));

  // Boundary flag = some 26-neighbour differs, checked independently node by node.
  size_t ones = 0;
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j)
      for (int k = 0; k < r; ++k) {
        bool differs = false;
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj)
            for (int dk = -1; dk <= 1; ++dk) {
              const int a = i + di, b = j + dj, c = k + dk;
              if (a < 0 || b < 0 || c < 0 || a >= r || b >= r || c >= r) continue;
              differs |= labels.nearest.at(a, b, c) != labels.nearest.at(i, j, k);
            }
        ASSERT_EQ(labels.boundary.at(i, j, k), differs ? 1 : 0) << i << " " << j << " " << k;
        ones += differs;
      }
  // The centre node is on the bisectors of all six faces; a face-interior node far from
  // any bisector is not.
  EXPECT_EQ(labels.boundary.at(16, 16, 16), 1);
  EXPECT_EQ(labels.boundary.at(16, 16, 0), 0);
  EXPECT_GT(ones, 0u);
  EXPECT_LT(ones, labels.boundary.data.size());
  // Distances: a node on the +z axis at z=1 is 1-h from the top face.
  EXPECT_NEAR(labels.distance.at(16, 16, 32), 1.0 - h, 1e-6);
}

TEST(CadVoronoiLabels, TangentEdgesOfFilletedBoxHaveNoCell) {
  // Filleted box: every curve is tangent, so no node in the band may carry a curve id.
  const GroundTruth gt = extractGroundTruth(test::makeFilletedBox(10.0, 2.0));
  const VoronoiLabels labels = computeVoronoiLabels(gt, 33);
  size_t curve_nodes = 0;
  for (size_t n = 0; n < labels.nearest.data.size(); ++n)
    curve_nodes += labels.nearest.data[n] < gt.surfaceId(0);
  EXPECT_EQ(curve_nodes, 0u);
}

TEST(CadVoronoiLabels, ConcaveEdgeOwnsOnlyTheMaterialSideWedge) {
  // An L-shaped block: a 2x2x1 box minus its 1x1x1 quarter leaves one concave edge. Seen
  // from the notch (outside) it has no cell: the bisector of its two faces is the boundary
  // instead (reference notes §3). From inside the material the same edge is convex, and the
  // nodes of the quadrant x<1, y<1 next to it have their foot on it.
  const TopoDS_Shape block = test::makeBox(2, 2, 1);
  const TopoDS_Shape notch = BRepPrimAPI_MakeBox(gp_Pnt(1, 1, -1), gp_Pnt(3, 3, 2)).Shape();
  const GroundTruth gt = extractGroundTruth(BRepAlgoAPI_Cut(block, notch).Shape());
  ASSERT_EQ(gt.surfaces.size(), 8u);
  const Vec3d corner = gt.frame.toCanonical({1, 1, 0});
  const int concave = curveWhere(gt, [&](const Vec3d& p) {
    return std::abs(p.x() - corner.x()) < 1e-9 && std::abs(p.y() - corner.y()) < 1e-9;
  });
  ASSERT_GE(concave, 0);
  const VoronoiLabels labels = computeVoronoiLabels(gt, 41);
  size_t notch_side = 0, material_side = 0, checked = 0, exact_agrees = 0;
  for (int i = 0; i < 41; ++i)
    for (int j = 0; j < 41; ++j)
      for (int k = 0; k < 41; ++k) {
        if (labels.nearest.at(i, j, k) != gt.curveId(concave) || labels.distance.at(i, j, k) < 1e-9) continue;
        const Vec3d p = labels.nearest.position(i, j, k);
        if (p.x() > corner.x() && p.y() > corner.y()) ++notch_side;
        if (p.x() < corner.x() && p.y() < corner.y()) ++material_side;
        if (checked < 20) {
          ++checked;
          exact_agrees += nearestPrimitiveExact(gt, p).primitive == gt.curveId(concave);
        }
      }
  EXPECT_EQ(notch_side, 0u);
  EXPECT_GT(material_side, 0u);
  EXPECT_EQ(exact_agrees, checked);
}

// The mesh query against the exact B-Rep query (BRepExtrema) at random points of the
// d <= 0.1 band. Printed numbers are the measured accuracy.
void expectMeshMatchesExact(const GroundTruth& gt, int wanted, double min_agreement, uint64_t seed) {
  const MeshNearestPrimitive mesh(gt);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0, agree = 0;
  double worst_distance_error = 0;
  while (tested < wanted) {
    const Vec3d p(u(rng), u(rng), u(rng));
    const MeshNearestPrimitive::Result m = mesh.query(p);
    if (m.distance > kExactBand) continue;
    const ExactNearest e = nearestPrimitiveExact(gt, p);
    ++tested;
    agree += m.primitive == e.primitive;
    worst_distance_error = std::max(worst_distance_error, std::abs(m.distance - e.distance));
  }
  const double agreement = double(agree) / tested;
  std::printf("nearest-primitive agreement with BRepExtrema: %d/%d = %.3f, worst |d_mesh - d_exact| = %.2e\n", agree,
              tested, agreement, worst_distance_error);
  EXPECT_GE(agreement, min_agreement);
  EXPECT_LT(worst_distance_error, 2 * kTriangulationDeflection);
}

TEST(CadVoronoiLabels, MeshQueryMatchesExactOnBox) {
  expectMeshMatchesExact(extractGroundTruth(test::makeBox(1, 2, 3)), 300, 0.99, 11);
}

TEST(CadVoronoiLabels, MeshQueryMatchesExactOnCylinder) {
  expectMeshMatchesExact(extractGroundTruth(test::makeCylinder(1.0, 1.5)), 300, 0.98, 12);
}

TEST(CadVoronoiLabels, MeshQueryMatchesExactOnFilletedBox) {
  expectMeshMatchesExact(extractGroundTruth(test::makeFilletedBox(10.0, 2.0)), 200, 0.97, 13);
}
