#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cad/add_gaussian_noise.h"
#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "cad/read_shape.h"
#include "cad/sample_curve.h"
#include "cad/sample_surface.h"
#include "cad/write_evaluation_layout.h"
#include "cad_test_shapes.h"
#include "core/error.h"
#include "io/ply.h"

using namespace nvd;
using namespace nvd::cad;

namespace {

std::map<std::string, int> surfaceTypes(const GroundTruth& gt) {
  std::map<std::string, int> m;
  for (const auto& s : gt.surfaces) ++m[surfaceTypeName(s.type)];
  return m;
}

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("nvd_cad_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace

TEST(CadGroundTruth, BoxHasSixPlanesTwelveLinesEightCorners) {
  const GroundTruth gt = extractGroundTruth(test::makeBox(2, 3, 4));
  EXPECT_EQ(gt.surfaces.size(), 6u);
  EXPECT_EQ(surfaceTypes(gt)["plane"], 6);
  ASSERT_EQ(gt.curves.size(), 12u);
  for (const auto& c : gt.curves) EXPECT_EQ(c.type, CurveType::Line);
  EXPECT_EQ(gt.corners.size(), 8u);
  EXPECT_EQ(gt.feCount(), 24u);
  EXPECT_EQ(gt.evCount(), 24u);
  for (const auto& l : gt.curve_corners) EXPECT_EQ(l.size(), 2u);
  // Canonical frame: bbox centred, diagonal 1.6, so every box corner is 0.8 from the origin.
  EXPECT_NEAR(gt.frame.scale, 1.6 / std::sqrt(29.0), 1e-9);
  for (const auto& v : gt.corners) EXPECT_NEAR(v.position.norm(), 0.8, 1e-7);
  // Lengths of the 12 edges: 4 of each box side, scaled.
  double total = 0;
  for (const auto& c : gt.curves) total += c.length;
  EXPECT_NEAR(total, 4 * (2 + 3 + 4) * gt.frame.scale, 1e-7);
  // Ids: curves first, then surfaces, then corners.
  EXPECT_EQ(gt.surfaceId(0), 12);
  EXPECT_EQ(gt.cornerId(0), 18);
  EXPECT_EQ(gt.primitiveCount(), 26);
}

TEST(CadGroundTruth, CylinderHasThreeFacesTwoCirclesNoCorner) {
  const GroundTruth gt = extractGroundTruth(test::makeCylinder(1.0, 2.0));
  EXPECT_EQ(gt.surfaces.size(), 3u);
  EXPECT_EQ(surfaceTypes(gt)["cylinder"], 1);
  EXPECT_EQ(surfaceTypes(gt)["plane"], 2);
  ASSERT_EQ(gt.curves.size(), 2u);
  for (const auto& c : gt.curves) {
    EXPECT_EQ(c.type, CurveType::Circle);
    EXPECT_NEAR(c.radius, gt.frame.scale, 1e-9);
    EXPECT_NEAR(c.length, 2 * M_PI * gt.frame.scale, 1e-7);
    EXPECT_TRUE(c.closed);
    EXPECT_FALSE(c.smooth);
  }
  EXPECT_EQ(gt.corners.size(), 0u);
  EXPECT_EQ(gt.seam_edges, 1);
  EXPECT_EQ(gt.feCount(), 4u);
  EXPECT_EQ(gt.evCount(), 0u);
  for (const auto& s : gt.surfaces)
    if (s.type == SurfaceType::Cylinder) {
      EXPECT_NEAR(s.radius, gt.frame.scale, 1e-9);
      EXPECT_NEAR(std::abs(s.axis.z()), 1.0, 1e-12);
    }
}

TEST(CadGroundTruth, FilletedBoxHasFilletCylindersAndCornerBlends) {
  const GroundTruth gt = extractGroundTruth(test::makeFilletedBox(10.0, 1.0));
  auto types = surfaceTypes(gt);
  EXPECT_EQ(gt.surfaces.size(), 26u);
  EXPECT_EQ(types["plane"], 6);
  EXPECT_EQ(types["cylinder"], 12);
  EXPECT_EQ(types["sphere"] + types["torus"], 8);
  for (const auto& s : gt.surfaces)
    if (s.type == SurfaceType::Cylinder || s.type == SurfaceType::Sphere) {
      EXPECT_NEAR(s.radius, 1.0 * gt.frame.scale, 1e-7);
    }
  // Every fillet boundary is tangent-continuous.
  int smooth = 0;
  for (const auto& c : gt.curves) smooth += c.smooth;
  EXPECT_EQ(smooth, int(gt.curves.size()));
  EXPECT_GT(gt.curves.size(), 0u);
}

TEST(CadSampling, SurfaceCountMatchesAreaAndPointsLieOnTheirSurface) {
  const GroundTruth gt = extractGroundTruth(test::makeFilletedBox(10.0, 2.0));
  const PrimitiveSamples samples = sampleSurfaces(gt, 10000.0, 7);
  double area = 0;
  size_t expected = 0;
  for (const auto& s : gt.surfaces) {
    area += s.area;
    expected += size_t(std::ceil(10000.0 * s.area));
  }
  EXPECT_EQ(samples.size(), expected);
  EXPECT_NEAR(double(samples.size()), 10000.0 * area, gt.surfaces.size() + 1.0);
  // Exact area of the rounded cube (side a, radius r): 6 (a-2r)^2 + 12 (pi r/2)(a-2r) + 4 pi r^2.
  const double a = 10.0, r = 2.0, s2 = gt.frame.scale * gt.frame.scale;
  EXPECT_NEAR(area, (6 * (a - 2 * r) * (a - 2 * r) + 12 * M_PI / 2 * r * (a - 2 * r) + 4 * M_PI * r * r) * s2, 1e-4);
  std::vector<size_t> per_face(gt.surfaces.size(), 0);
  double worst = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const GtSurface& s = gt.surfaces[samples.primitive[i]];
    ++per_face[samples.primitive[i]];
    const Vec3d& p = samples.points[i];
    double err = 0;
    if (s.type == SurfaceType::Plane) err = std::abs((p - s.location).dot(s.axis));
    if (s.type == SurfaceType::Sphere) err = std::abs((p - s.location).norm() - s.radius);
    if (s.type == SurfaceType::Cylinder) {
      const Vec3d d = p - s.location;
      err = std::abs((d - d.dot(s.axis) * s.axis).norm() - s.radius);
    }
    worst = std::max(worst, err);
    EXPECT_NEAR(samples.normals[i].norm(), 1.0, 1e-9);
  }
  EXPECT_LT(worst, 1e-6);
  for (size_t f = 0; f < gt.surfaces.size(); ++f)
    EXPECT_EQ(per_face[f], size_t(std::ceil(10000.0 * gt.surfaces[f].area)));
  // Outward normals on a solid: the sample normal points away from the part's centre.
  size_t outward = 0;
  for (size_t i = 0; i < samples.size(); ++i) outward += samples.normals[i].dot(samples.points[i]) > 0;
  EXPECT_EQ(outward, samples.size());
}

TEST(CadSampling, CurveSamplesLieOnTheCurveAndAreEvenlySpaced) {
  const GroundTruth gt = extractGroundTruth(test::makeCylinder(1.0, 2.0));
  const PrimitiveSamples samples = sampleCurves(gt, 1000.0);
  for (size_t c = 0; c < gt.curves.size(); ++c) {
    const GtCurve& circle = gt.curves[c];
    std::vector<Vec3d> pts;
    for (size_t i = 0; i < samples.size(); ++i)
      if (samples.primitive[i] == int(c)) pts.push_back(samples.points[i]);
    const size_t n = size_t(std::ceil(1000.0 * circle.length));
    ASSERT_EQ(pts.size(), n);
    const double spacing = circle.length / double(n);
    const double chord = 2 * circle.radius * std::sin(spacing / (2 * circle.radius));
    for (size_t i = 0; i < pts.size(); ++i) {
      const Vec3d d = pts[i] - circle.location;
      EXPECT_NEAR(d.dot(circle.direction), 0.0, 1e-9);
      EXPECT_NEAR(d.norm(), circle.radius, 1e-9);
      // Consecutive samples, including the wrap-around pair of the closed circle.
      EXPECT_NEAR((pts[(i + 1) % n] - pts[i]).norm(), chord, 1e-7);
    }
  }
}

TEST(CadSampling, LineSamplesCoverTheSegmentUniformly) {
  const GroundTruth gt = extractGroundTruth(test::makeBox(1, 2, 3));
  const PrimitiveSamples samples = sampleCurves(gt, 1000.0);
  const GtCurve& line = gt.curves[0];
  std::vector<double> t;
  for (size_t i = 0; i < samples.size(); ++i)
    if (samples.primitive[i] == 0) {
      const Vec3d d = samples.points[i] - line.start;
      EXPECT_NEAR((d - d.dot(line.direction) * line.direction).norm(), 0.0, 1e-9);
      t.push_back(std::abs(d.dot(line.direction)));
    }
  const size_t n = size_t(std::ceil(1000.0 * line.length));
  ASSERT_EQ(t.size(), n);
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(t[i], (i + 0.5) * line.length / n, 1e-9);
}

TEST(CadPoisson, ExactCountAndMinimumSpacing) {
  const GroundTruth gt = extractGroundTruth(test::makeBox(1, 1, 1));
  const size_t n = 2000;
  const PoissonPoints pp = poissonDiskPoints(gt, n, 3);
  ASSERT_EQ(pp.samples.size(), n);
  double area = 0;
  for (const auto& s : gt.surfaces) area += s.area;
  // A maximal random packing keeps the radius near 0.7-1 sqrt(A/n); far below means no pruning.
  EXPECT_GT(pp.min_spacing, 0.5 * std::sqrt(area / double(n)));
  double min_d2 = 1e9;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) min_d2 = std::min(min_d2, (pp.samples.points[i] - pp.samples.points[j]).squaredNorm());
  EXPECT_GE(std::sqrt(min_d2), pp.min_spacing);
  const double h = 0.8 / std::sqrt(3.0);
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(pp.samples.points[i].cwiseAbs().maxCoeff(), h, 1e-9);
}

TEST(CadPoisson, NoiseHasRequestedSigma) {
  std::vector<Vec3d> pts(20000, Vec3d::Zero());
  addGaussianNoise(pts, 0.01, 1.6, 5);
  double sum2 = 0;
  for (const auto& p : pts) sum2 += p.squaredNorm();
  EXPECT_NEAR(std::sqrt(sum2 / (3.0 * pts.size())), 0.016, 0.0005);
}

TEST(CadLayout, WritesEvaluationFiles) {
  const std::string dir = tempDir("layout");
  const GroundTruth gt = extractGroundTruth(test::makeBox(1, 1, 1));
  const EvaluationLayoutSummary summary = writeEvaluationLayout(gt, dir);
  const io::PlyPoints vertices = io::readPlyPoints(dir + "/vertices.ply");
  EXPECT_EQ(vertices.points.size(), 8u);
  const io::PlyPoints curves = io::readPlyPoints(dir + "/curves.ply");
  EXPECT_EQ(curves.points.size(), summary.curve_samples);
  ASSERT_EQ(curves.int_props.at("primitive_index").size(), curves.points.size());
  EXPECT_EQ(*std::max_element(curves.int_props.at("primitive_index").begin(), curves.int_props.at("primitive_index").end()), 11);
  const io::PlyPoints surfaces = io::readPlyPoints(dir + "/surfaces.ply");
  EXPECT_EQ(surfaces.points.size(), summary.surface_samples);
  EXPECT_EQ(*std::max_element(surfaces.int_props.at("primitive_index").begin(), surfaces.int_props.at("primitive_index").end()), 5);
  std::ifstream adj(dir + "/adj_matrix.txt");
  std::vector<std::string> lines;
  for (std::string l; std::getline(adj, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 1u + 6u + 1u + 12u);
  EXPECT_EQ(lines[0], "FE");
  EXPECT_EQ(lines[7], "EV");
  for (int s = 0; s < 6; ++s) {
    std::istringstream in(lines[1 + s]);
    int idx, c, count = 0;
    in >> idx;
    EXPECT_EQ(idx, s);
    while (in >> c) ++count;
    EXPECT_EQ(count, 4);
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/gt.json"));
}

TEST(CadReadShape, RoundTripsBrepAndRejectsBadFiles) {
  const std::string dir = tempDir("read");
  const std::string brep = dir + "/box.brep";
  ASSERT_TRUE(BRepTools::Write(test::makeBox(1, 2, 3), brep.c_str()));
  EXPECT_EQ(extractGroundTruth(readShape(brep)).surfaces.size(), 6u);

  EXPECT_THROW(readShape(dir + "/missing.step"), Error);
  std::ofstream(dir + "/junk.step") << "not a step file\n";
  EXPECT_THROW(readShape(dir + "/junk.step"), Error);
  std::ofstream(dir + "/junk.iges") << "not an iges file\n";
  EXPECT_THROW(readShape(dir + "/junk.iges"), Error);
  std::ofstream(dir + "/junk.brep") << "not a brep file\n";
  EXPECT_THROW(readShape(dir + "/junk.brep"), Error);
  std::ofstream(dir + "/part.txt") << "text\n";
  EXPECT_THROW(readShape(dir + "/part.txt"), Error);
  TopoDS_Compound empty;
  BRep_Builder builder;
  builder.MakeCompound(empty);
  ASSERT_TRUE(BRepTools::Write(empty, (dir + "/empty.brep").c_str()));
  try {
    readShape(dir + "/empty.brep");
    ADD_FAILURE() << "empty shape accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

// Debian's occt-misc samples; their surface census is in shared/notes/peers-and-data.md §3.2.
// occt-misc is one of scripts/setup.sh's base packages: without it this fails, not skips.
TEST(CadRealFiles, OcctMiscSamples) {
  const std::string data = "/usr/share/opencascade/data";
  ASSERT_TRUE(std::filesystem::exists(data + "/step/screw.step")) << "occt-misc not installed (scripts/setup.sh base)";
  const GroundTruth screw = extractGroundTruth(readShape(data + "/step/screw.step"));
  auto types = surfaceTypes(screw);
  EXPECT_EQ(types["plane"], 4);
  EXPECT_EQ(types["cylinder"], 1);
  EXPECT_EQ(types["cone"], 2);
  EXPECT_EQ(types["torus"], 3);
  const GroundTruth room = extractGroundTruth(readShape(data + "/occ/Room.brep"));
  EXPECT_EQ(room.surfaces.size(), 5u);  // an open box
  EXPECT_EQ(room.curves.size(), 12u);
  EXPECT_EQ(room.corners.size(), 8u);
  EXPECT_EQ(room.feCount(), 20u);       // the 4 rim edges touch one face each
  // The IGES hammer is sewn into the same topology as the .brep hammer.
  const GroundTruth hammer_brep = extractGroundTruth(readShape(data + "/occ/hammer.brep"));
  const GroundTruth hammer_iges = extractGroundTruth(readShape(data + "/iges/hammer.iges"));
  EXPECT_EQ(hammer_iges.surfaces.size(), hammer_brep.surfaces.size());
  EXPECT_EQ(hammer_iges.curves.size(), hammer_brep.curves.size());
  EXPECT_EQ(hammer_iges.corners.size(), hammer_brep.corners.size());
  EXPECT_EQ(types["other"], 0);
  EXPECT_EQ(surfaceTypes(hammer_brep)["other"], int(hammer_brep.surfaces.size()));  // B-spline, reported as such
}
