// End to end with the ground-truth boundary: CAD part -> 10k Poisson points (no normals) ->
// UDF on the GPU -> the part's Voronoi labels as the boundary -> cells -> fit::reconstruct ->
// the evaluation layout, scored by eval::evaluateShape against the part's ground truth.
// Parts: a box, a cylinder, a box with its four vertical edges filleted (tangent joints), and
// a plate with four through holes. Asserted: exact surface and curve counts by type, exact
// vertex count, FE and EV as exact as the metric sees them (F1 = 1), curve and vertex F1 >=
// 0.95, and surface F1 above an absolute floor per part, just under its measured value (the
// ground truth scored against its own resampling, the metric's "ceiling" of
// shared/notes/peers-and-data.md §6, is printed beside it but is no bound: one resample,
// beaten by the prediction on half the parts). The B-Rep (fit/brep/model_solid.h) of each is one
// valid closed solid with the CAD part's face count and a volume within 1 %. The filleted box
// falls short of these goals; its test asserts what it reaches and prints the gap.
//
// R = 128 keeps the suite short; the fillets (r = 0.12) are 10 voxels, the holes 5.
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "../cad/cad_test_shapes.h"
#include "../support/gpu_test.h"
#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "cad/voronoi_labels.h"
#include "cad/write_evaluation_layout.h"
#include "eval/evaluation_layout.h"
#include "eval/metrics.h"
#include "fit/complete_model.h"
#include "fit/brep/model_solid.h"
#include "fit/reconstruct.h"
#include "fit/output/write_reconstruction.h"
#include "grid/cells.h"
#include "grid/udf.h"
#include "normals/prepare_cloud.h"

namespace nvd {
namespace {

constexpr int kResolution = 128;

struct PartResult {
  fit::Reconstruction reconstruction;
  fit::SolidResult solid;
  fit::CompletionReport completion;
  double cad_volume = 0;  // canonical units^3
  eval::ShapeMetrics metrics;
  eval::ShapeMetrics ceiling;  // the ground truth against its own resampling
};

std::map<std::string, int> surfaceTypes(const fit::Reconstruction& r) {
  std::map<std::string, int> m;
  for (const auto& s : r.surfaces) ++m[surfaceTypeName(s.surface.type)];
  return m;
}
std::map<std::string, int> curveTypes(const fit::Reconstruction& r) {
  std::map<std::string, int> m;
  for (const auto& c : r.curves) ++m[curveTypeName(c.curve.type)];
  return m;
}

// The part with every edge parallel to z rounded to `radius`.
TopoDS_Shape withVerticalEdgesFilleted(const TopoDS_Shape& part, double radius) {
  BRepFilletAPI_MakeFillet fillet(part);
  for (TopExp_Explorer ex(part, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    TopExp_Explorer v(e, TopAbs_VERTEX);
    const gp_Pnt a = BRep_Tool::Pnt(TopoDS::Vertex(v.Current()));
    v.Next();
    const gp_Pnt b = BRep_Tool::Pnt(TopoDS::Vertex(v.Current()));
    if (std::abs(a.Z() - b.Z()) > 1e-9) fillet.Add(radius, e);
  }
  fillet.Build();
  return fillet.Shape();
}

class ReconstructParts : public testing::GpuTest {
 protected:
  // The ground truth's primitives: the file's faces, or faces on one surface merged (nvd gt's
  // default), which also gives the boundary its labels.
  cad::GtPrimitives truth_ = cad::GtPrimitives::PerFace;
  // Gaussian noise on the points, as a share of the canonical diagonal (1.6), seeded.
  double noise_ = 0;
  // The noisy cloud prepared as reconstruct prepares it (normals/prepare_cloud.h: normals
  // estimated, points denoised) and fitted with the input's noise, marked denoised.
  bool denoise_ = false;

  // `cut` may add boundary voxels to the ground-truth mask before the cells are extracted (a
  // boundary source that splits a face into several cells).
  // `edit` may change the reconstruction before its solid is built; the completion
  // (fit/complete_model.h) then runs with `completion`.
  PartResult run(const TopoDS_Shape& shape, const std::string& name,
                 const std::function<void(BoundaryMask&)>& cut = nullptr,
                 const std::function<void(fit::Reconstruction&, const UdfGrid&)>& edit = nullptr,
                 const fit::CompletionOptions& completion = {}, bool true_normals = false) {
    const cad::GroundTruth gt = cad::extractGroundTruth(shape, nullptr, truth_);
    const cad::PoissonPoints poisson = cad::poissonDiskPoints(gt, 10000, 1);
    PointCloud cloud;  // canonical already; no normals, as from a scanner, unless asked for
    std::mt19937 random(7);
    std::normal_distribution<double> gauss(0.0, noise_ * 1.6);
    for (const auto& p : poisson.samples.points)
      cloud.points.push_back((p + Vec3d(gauss(random), gauss(random), gauss(random))).cast<float>());
    if (true_normals)
      for (const auto& n : poisson.samples.normals) cloud.normals.push_back(n.cast<float>());
    fit::ReconstructOptions fit_options;
    if (denoise_) {
      normals::PrepareOptions prepare;
      prepare.voxel = gridSpacing(kResolution);
      normals::PreparedCloud prepared = normals::prepareCloud(std::move(cloud), prepare);
      EXPECT_TRUE(prepared.denoise.applied);
      cloud = std::move(prepared.cloud);
      fit_options = fit::forDenoisedPoints(fit_options, prepared.denoise);
    }
    const UdfGrid udf = grid::computePointUdf(context(), cloud, kResolution);
    cad::VoronoiLabels labels = cad::computeVoronoiLabels(gt, kResolution);
    if (cut) cut(labels.boundary);
    const grid::CellsResult cells = grid::extractCells(context(), udf, labels.boundary);
    PartResult out;
    out.reconstruction = fit::reconstruct(udf, cells.labels, cloud, fit_options);
    if (edit) edit(out.reconstruction, udf);
    const fit::SolidResult first = fit::buildModelSolid(out.reconstruction, udf, cloud);
    fit::Completion completed =
        fit::completeModel(std::move(out.reconstruction), first, udf, cloud, fit_options, CanonicalFrame{}, completion);
    out.completion = std::move(completed.report);
    out.solid = std::move(completed.solid);
    out.reconstruction = fit::withSolidSurfaces(std::move(completed.model), out.solid);
    GProp_GProps props;
    BRepGProp::VolumeProperties(gt.shape, props);
    out.cad_volume = props.Mass();
    const std::string dir = (std::filesystem::temp_directory_path() / ("nvd_parts_" + name)).string();
    std::filesystem::remove_all(dir);
    cad::writeEvaluationLayout(gt, dir + "/gt", 0);
    cad::writeEvaluationLayout(gt, dir + "/resampled", 99);
    const eval::EvaluationLayout truth = eval::readEvaluationLayout(dir + "/gt");
    const eval::EvaluationLayout resampled = eval::readEvaluationLayout(dir + "/resampled");
    const eval::EvaluationLayout predicted =
        eval::removeEmptyPrimitives(fit::reconstructionLayout(out.reconstruction, udf, CanonicalFrame{}, 0));
    out.metrics = eval::evaluateShape(predicted, truth);
    out.ceiling = eval::evaluateShape(resampled, truth);
    std::filesystem::remove_all(dir);
    if (std::getenv("NVD_TEST_VERBOSE"))
      for (const auto& s : out.reconstruction.surfaces)
        std::printf("  surface %s at (%.3f %.3f %.3f) axis (%.3f %.3f %.3f) r %.4f angle %.4f nodes %zu error %.5f%s%s\n",
                    surfaceTypeName(s.surface.type), s.surface.location.x(), s.surface.location.y(),
                    s.surface.location.z(), s.surface.axis.x(), s.surface.axis.y(), s.surface.axis.z(), s.surface.radius,
                    s.surface.semi_angle, s.nodes.size(), s.error, s.from_residue ? " residue" : "",
                    s.from_completion ? " completion" : "");
    if (std::getenv("NVD_TEST_VERBOSE"))
      for (const auto& c : out.reconstruction.curves)
        std::printf("  curve %s %s surfaces %d-%d (%s/%s) length %.3f inliers %zu error %.4f r %.4f/%.4f vertices %zu\n",
                    curveTypeName(c.curve.type), fit::curveSourceName(c.source), c.surfaces[0], c.surfaces[1],
                    surfaceTypeName(out.reconstruction.surfaces[c.surfaces[0]].surface.type),
                    surfaceTypeName(out.reconstruction.surfaces[c.surfaces[1]].surface.type), fit::curveLength(c.curve),
                    c.inliers, c.error, c.curve.radius, c.curve.minor_radius, c.vertices.size());
    const auto& m = out.metrics;
    std::printf("%s: solid %s, %d faces, %d surfaces snapped, volume %.5f vs CAD %.5f (%+.2f %%): %s\n", name.c_str(),
                out.solid.valid ? "valid" : "NOT valid", out.solid.faces, out.solid.snapped, out.solid.volume, out.cad_volume,
                100.0 * (out.solid.volume / out.cad_volume - 1.0), out.solid.status.c_str());
    std::printf("%s: %zu surfaces, %zu curves, %zu vertices; F1 V %.3f C %.3f S %.3f (ceiling %.3f), FE %.3f EV %s\n",
                name.c_str(), out.reconstruction.surfaces.size(), out.reconstruction.curves.size(),
                out.reconstruction.vertices.size(), m.vertices.f1.value_or(-1), m.curves.f1.value_or(-1),
                m.surfaces.f1.value_or(-1), out.ceiling.surfaces.f1.value_or(-1), m.fe.f1.value_or(-1),
                m.ev.f1 ? std::to_string(*m.ev.f1).c_str() : "-");
    return out;
  }

  // Issue 11: one valid closed solid, volume within 1 % of the CAD part's.
  static void expectSolid(const PartResult& p, int faces) {
    EXPECT_TRUE(p.solid.valid) << p.solid.status;
    EXPECT_TRUE(p.solid.closed);
    EXPECT_EQ(p.solid.faces, faces);
    EXPECT_NEAR(p.solid.volume / p.cad_volume, 1.0, 0.01);
    EXPECT_GE(p.solid.points_on_faces, 0.98);
    expectModelSurfacesAreTheFaces(p);
  }

  // The model's surfaces are the solid's: every face of the solid (model.step) lies on the
  // model surface it is assigned to (model.json's), within 1e-9.
  static void expectModelSurfacesAreTheFaces(const PartResult& p) {
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(p.solid.shape, TopAbs_FACE, faces);
    ASSERT_EQ(size_t(faces.Extent()), p.solid.face_surfaces.size());
    double worst = 0;
    for (int f = 1; f <= faces.Extent(); ++f) {
      const int s = p.solid.face_surfaces[f - 1];
      if (s < 0) continue;
      ASSERT_LT(size_t(s), p.reconstruction.surfaces.size());
      const BRepAdaptor_Surface face(TopoDS::Face(faces(f)));
      for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 4; ++j) {
          const double u = face.FirstUParameter() + 0.25 * i * (face.LastUParameter() - face.FirstUParameter());
          const double v = face.FirstVParameter() + 0.25 * j * (face.LastVParameter() - face.FirstVParameter());
          const gp_Pnt P = face.Value(u, v);
          worst = std::max(worst, fit::surfaceDistance(p.reconstruction.surfaces[s].surface, Vec3d(P.X(), P.Y(), P.Z())));
        }
    }
    EXPECT_LE(worst, 1e-9);
  }

  // `surface_floor`: the part's measured surface F1 at R = 128, less the metric's rounding.
  static void expectScores(const PartResult& p, double surface_floor) {
    const auto& m = p.metrics;
    if (m.curves.f1) {
      EXPECT_GE(*m.curves.f1, 0.95);
    }
    if (m.vertices.f1) {
      EXPECT_GE(*m.vertices.f1, 0.95);
    }
    ASSERT_TRUE(m.surfaces.f1);
    EXPECT_GE(*m.surfaces.f1, surface_floor);
    if (m.fe.f1) {
      EXPECT_NEAR(*m.fe.f1, 1.0, 1e-3);
    }
    if (m.ev.f1) {
      EXPECT_NEAR(*m.ev.f1, 1.0, 1e-3);
    }
  }
};

TEST_F(ReconstructParts, Box) {
  const PartResult p = run(cad::test::makeBox(1.0, 0.8, 0.6), "box");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 6}}));
  EXPECT_EQ(curveTypes(p.reconstruction), (std::map<std::string, int>{{"line", 12}}));
  EXPECT_EQ(p.reconstruction.vertices.size(), 8u);
  expectScores(p, 0.86);  // measured 0.867
  expectSolid(p, 6);
}

// The top plane's support cut to the half x < 0: bounded to it, the top face stops short
// and the labelling closes the other half wrongly, so few input points lie on the solid's
// faces; the second try with whole faces gives the box back.
TEST_F(ReconstructParts, FaceBoundedShortOfItsSupportIsTriedWhole) {
  const PartResult p = run(cad::test::makeBox(1.0, 0.8, 0.6), "box_short_top", nullptr,
                           [](fit::Reconstruction& r, const UdfGrid& udf) {
                             const size_t R = size_t(udf.resolution);
                             int top = -1;
                             for (size_t s = 0; s < r.surfaces.size(); ++s)
                               if (r.surfaces[s].surface.type == SurfaceType::Plane &&
                                   std::abs(r.surfaces[s].surface.axis.z()) > 0.99 &&
                                   (top < 0 || r.surfaces[s].surface.location.z() > r.surfaces[top].surface.location.z()))
                                 top = int(s);
                             ASSERT_GE(top, 0);
                             auto& nodes = r.surfaces[top].nodes;
                             nodes.erase(std::remove_if(nodes.begin(), nodes.end(),
                                                        [&](size_t v) { return udf.position(int(v / (R * R)), 0, 0).x() > 0; }),
                                         nodes.end());
                           });
  EXPECT_TRUE(p.solid.whole_faces) << p.solid.status;
  expectSolid(p, 6);
}

// The model without its top plane (the edit removes it, and the curves and vertices the
// completion reads again): the top's input points lie off the solid's faces, so the status
// names them and is not "ok"; with the completion, RANSAC over them finds the plane again
// and the box comes back whole.
void withoutTopPlane(fit::Reconstruction& r, const UdfGrid&) {
  int top = -1;
  for (size_t s = 0; s < r.surfaces.size(); ++s)
    if (r.surfaces[s].surface.type == SurfaceType::Plane && std::abs(r.surfaces[s].surface.axis.z()) > 0.99 &&
        (top < 0 || r.surfaces[s].surface.location.z() > r.surfaces[top].surface.location.z()))
      top = int(s);
  ASSERT_GE(top, 0);
  r.surfaces.erase(r.surfaces.begin() + top);
  r.curves.clear();
  r.vertices.clear();
  r.ff.clear();
}

TEST_F(ReconstructParts, MissingFaceIsReportedNotOk) {
  fit::CompletionOptions report_only;
  report_only.complete = false;
  const PartResult p = run(cad::test::makeBox(1.0, 0.8, 0.6), "box_no_top_reported", nullptr, withoutTopPlane, report_only);
  ASSERT_EQ(p.completion.unexplained.size(), 1u) << p.solid.status;
  EXPECT_GT(p.completion.unexplained[0].points.size(), 1000u);  // the top: a fifth of the part's area
  const TopoDS_Shape box = cad::test::makeBox(1.0, 0.8, 0.6);
  const Vec3d top_centre = cad::extractGroundTruth(box).frame.toCanonical(Vec3d(0.5, 0.4, 0.6));
  EXPECT_LT((p.completion.unexplained[0].centre - top_centre).norm(), 0.02);
  EXPECT_EQ(p.solid.status.rfind("ok", 0), std::string::npos) << p.solid.status;
  EXPECT_NE(p.solid.status.find("features missing: 1 cluster of"), std::string::npos) << p.solid.status;
  EXPECT_EQ(p.completion.added_surfaces, 0);
}

TEST_F(ReconstructParts, MissingFaceIsFoundFromTheUnexplainedPoints) {
  const PartResult p = run(cad::test::makeBox(1.0, 0.8, 0.6), "box_no_top_completed", nullptr, withoutTopPlane);
  EXPECT_EQ(p.completion.added_surfaces, 1);
  EXPECT_TRUE(p.completion.unexplained.empty());
  EXPECT_EQ(p.solid.status.rfind("ok", 0), 0u) << p.solid.status;
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 6}}));
  EXPECT_EQ(curveTypes(p.reconstruction), (std::map<std::string, int>{{"line", 12}}));
  EXPECT_EQ(p.reconstruction.vertices.size(), 8u);
  expectSolid(p, 6);
}

TEST_F(ReconstructParts, Cylinder) {
  const PartResult p = run(cad::test::makeCylinder(0.4, 0.9), "cylinder");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 1}, {"plane", 2}}));
  EXPECT_EQ(curveTypes(p.reconstruction), (std::map<std::string, int>{{"circle", 2}}));
  for (const auto& c : p.reconstruction.curves) EXPECT_TRUE(c.curve.closed());
  EXPECT_EQ(p.reconstruction.vertices.size(), 0u);
  expectScores(p, 0.93);  // measured 0.933
  expectSolid(p, 3);
}

// A boundary that cuts a wide cylinder's side into 32 strips, each flat enough to pass as a
// plane: merging must see that the union of two strips is no plane but a cylinder, and end
// with the CAD part's one cylinder and two planes.
TEST_F(ReconstructParts, WideCylinderCutIntoStripsMergesBackIntoOneCylinder) {
  const int strips = 32;
  const PartResult p = run(cad::test::makeCylinder(0.5, 0.2), "cylinder_strips", [&](BoundaryMask& mask) {
    const int R = mask.resolution;
    const double voxel = 2.0 / (R - 1), pi = std::acos(-1.0);
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < R; ++j) {
        const double x = -1.0 + i * voxel, y = -1.0 + j * voxel, r = std::hypot(x, y);
        if (r < 0.3) continue;  // the planes' cells stay whole
        const double step = 2.0 * pi / strips, a = std::atan2(y, x) + pi;
        const double off = std::abs(a - step * std::round(a / step)) * r;  // distance to the nearest cut
        if (off > 0.75 * voxel) continue;
        for (int k = 0; k < R; ++k) mask.data[(size_t(i) * R + j) * R + k] = 1;
      }
  });
  EXPECT_GT(p.reconstruction.cells, 32);
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 1}, {"plane", 2}}));
  expectSolid(p, 3);
}

// A block with a low step on top (0.05 high, 4 voxels): the boundary here leaves the step's
// wall no cell at all (every voxel within 3 voxels of it is boundary), so no cell fit can find
// it. Its input points sit voxels away from both top planes, and the residue RANSAC over the
// points no surface explains must recover it: 8 planes and a solid of the CAD's volume, where
// a missing wall leaves a slab of the wrong side (9 % of the volume).
TEST_F(ReconstructParts, StepWallWithoutCellIsFoundFromItsPoints) {
  const TopoDS_Shape block = cad::test::makeBox(1.0, 0.8, 0.3);
  const TopoDS_Shape cut = BRepPrimAPI_MakeBox(gp_Pnt(0.5, -0.1, 0.25), gp_Pnt(1.1, 0.9, 0.4)).Shape();
  const TopoDS_Shape stepped = BRepAlgoAPI_Cut(block, cut).Shape();
  const CanonicalFrame frame = cad::extractGroundTruth(stepped).frame;
  const Vec3d wall_low = frame.toCanonical(Vec3d(0.5, 0.0, 0.25)), wall_high = frame.toCanonical(Vec3d(0.5, 0.0, 0.3));
  const PartResult p = run(stepped, "step_wall", [&](BoundaryMask& mask) {
    const int R = mask.resolution;
    const double voxel = 2.0 / (R - 1);
    for (int i = 0; i < R; ++i)
      for (int k = 0; k < R; ++k) {
        const double x = -1.0 + i * voxel, z = -1.0 + k * voxel;
        if (std::abs(x - wall_low.x()) > 3 * voxel || z < wall_low.z() - 3 * voxel || z > wall_high.z() + 3 * voxel)
          continue;
        for (int j = 0; j < R; ++j) mask.data[(size_t(i) * R + j) * R + k] = 1;
      }
  });
  EXPECT_GE(p.reconstruction.residue_points, 20);
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 8}}));
  expectSolid(p, 8);
}

TEST_F(ReconstructParts, BoxWithFilletedVerticalEdges) {
  const PartResult p = run(withVerticalEdgesFilleted(cad::test::makeBox(1.0, 0.8, 0.6), 0.12), "filleted_box");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 4}, {"plane", 6}}));
  // 8 tangent lines along the fillets, 8 lines and 8 arcs around the top and bottom faces,
  // 16 vertices where arcs meet lines tangentially. Tangent joints are the known gap: at
  // R = 128 one tangent line comes out as a flat ellipse and the tangent vertices sit up to a
  // few voxels off. The goals (the other parts' bounds) are not met, so each measured value is
  // asserted within a small margin and printed with its goal; when one rises, move its
  // assertion to the goal.
  EXPECT_EQ(p.reconstruction.vertices.size(), 16u);
  std::map<std::string, int> curves = curveTypes(p.reconstruction);
  std::string curve_text;
  for (const auto& [type, n] : curves) curve_text += " " + type + " " + std::to_string(n);
  std::printf("KNOWN GAP filleted_box curves:%s (goal: circle 8 line 16)\n", curve_text.c_str());
  EXPECT_EQ(curves, (std::map<std::string, int>{{"circle", 8}, {"ellipse", 1}, {"line", 15}}));
  const auto& m = p.metrics;
  const auto expectGap = [&](const char* what, std::optional<double> value, double measured, double goal) {
    ASSERT_TRUE(value.has_value()) << what;
    std::printf("KNOWN GAP filleted_box %s %.3f (goal >= %.3f, short by %.3f)\n", what, *value, goal, goal - *value);
    RecordProperty(std::string("gap_") + what, std::to_string(*value) + " (goal " + std::to_string(goal) + ")");
    EXPECT_NEAR(*value, measured, 0.01) << what << " moved from the measured " << measured << " (goal " << goal << ")";
  };
  expectGap("curve_F1", m.curves.f1, 0.908, 0.95);
  expectGap("vertex_F1", m.vertices.f1, 0.800, 0.95);
  expectGap("EV_F1", m.ev.f1, 0.923, 1.0);
  // Goal: the other parts' "within 0.03 of the ceiling" (0.860 here), read as a floor.
  expectGap("surface_F1", m.surfaces.f1, 0.800, p.ceiling.surfaces.f1.value_or(1) - 0.03);
  EXPECT_NEAR(m.fe.f1.value_or(0), 1.0, 1e-3);
  // The fillets are snapped into tangency with their planes, so expectSolid's check that the
  // model's surfaces are the solid's faces' sees moved surfaces.
  EXPECT_GT(p.solid.snapped, 0);
  expectSolid(p, 10);
}

// A thin plate (0.085 thick on a 1.0 part) with its four vertical corners rounded: each
// round's cell, between the boundary bands of the plate's faces, holds too few input points
// for its type to be chosen on them, and on its projected nodes (which bend towards the faces
// beside it) a torus can beat the cylinder (synthetic part 110006 at R = 256: four corner
// tori, +12.6 % of the volume). Grown over the whole round, the support holds enough points to
// choose again. Without that second choice, two of these four rounds come out as tori.
TEST_F(ReconstructParts, ThinPlateCornerRoundsAreCylinders) {
  const PartResult p = run(withVerticalEdgesFilleted(cad::test::makeBox(1.0, 0.8, 0.085), 0.1), "thin_plate_rounds");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 4}, {"plane", 6}}));
  expectSolid(p, 10);
}

TEST_F(ReconstructParts, PlateWithFourHoles) {
  TopoDS_Shape plate = cad::test::makeBox(1.2, 0.9, 0.2);
  for (const auto& [x, y] : {std::pair{0.25, 0.25}, {0.95, 0.25}, {0.25, 0.65}, {0.95, 0.65}}) {
    const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, -0.1), gp::DZ()), 0.08, 0.4).Shape();
    plate = BRepAlgoAPI_Cut(plate, hole).Shape();
  }
  const PartResult p = run(plate, "plate_with_holes");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 4}, {"plane", 6}}));
  EXPECT_EQ(curveTypes(p.reconstruction), (std::map<std::string, int>{{"circle", 8}, {"line", 12}}));
  EXPECT_EQ(p.reconstruction.vertices.size(), 8u);
  expectScores(p, 0.835);  // measured 0.840
  expectSolid(p, 10);
}

// A closed spherical shell whose wall is 1.5 voxels thick: both sides share the band, and the
// flood fill from the grid's border cannot reach the cavity, so the grid alone reads the
// whole ball as material. The input points' outward normals on the inner sphere point into
// the cavity: it is outside, and the solid is the shell.
TEST_F(ReconstructParts, ThinSphericalShellIsAShell) {
  const double outer = 0.5;
  // Canonical diagonal 1.6 over the ball's sqrt(3): a voxel at R = 128 is 2/127 / scale.
  const double voxel_user = 2.0 / (kResolution - 1) / (1.6 / (2 * outer * std::sqrt(3.0)));
  const TopoDS_Shape ball = BRepPrimAPI_MakeSphere(outer).Shape();
  const TopoDS_Shape cavity = BRepPrimAPI_MakeSphere(outer - 1.5 * voxel_user).Shape();
  const TopoDS_Shape shell = BRepAlgoAPI_Cut(ball, cavity).Shape();
  const PartResult p = run(shell, "thin_shell", nullptr, nullptr, {}, true);
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"sphere", 2}}));
  EXPECT_TRUE(p.solid.valid) << p.solid.status;
  EXPECT_NEAR(p.solid.volume / p.cad_volume, 1.0, 0.02) << p.solid.status;
}

// A cylinder whose side the CAD file splits at two seams into half cylinders: scored and
// labelled per primitive (faces on one surface merged), it is one cylinder, two planes and two
// closed circles, and its solid the cylinder.
TEST_F(ReconstructParts, CylinderSplitAtItsSeamIsOneCylinder) {
  truth_ = cad::GtPrimitives::PerPrimitive;
  const PartResult p = run(cad::test::makeSplitCylinder(), "split_cylinder");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 1}, {"plane", 2}}));
  EXPECT_EQ(curveTypes(p.reconstruction), (std::map<std::string, int>{{"circle", 2}}));
  EXPECT_EQ(p.reconstruction.vertices.size(), 0u);
  expectScores(p, 0.90);
  expectSolid(p, 3);
}

// A sphere through a slab shows two caps, apart: one primitive (SurfaceGrowth::mergeDisjoint),
// as the ground truth of primitives counts it; each cap's own fit gave two spheres.
TEST_F(ReconstructParts, SphereCapsApartAreOneSphere) {
  truth_ = cad::GtPrimitives::PerPrimitive;
  TopoDS_Shape slab = BRepPrimAPI_MakeBox(gp_Pnt(-0.5, -0.5, -0.2), gp_Pnt(0.5, 0.5, 0.2)).Shape();
  slab = BRepAlgoAPI_Fuse(slab, BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 0.32).Shape()).Shape();
  const PartResult p = run(slab, "slab_with_sphere_caps");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 6}, {"sphere", 1}}));
  EXPECT_EQ(curveTypes(p.reconstruction).at("circle"), 2);
  expectScores(p, 0.85);  // measured 0.886
  expectSolid(p, 8);
}

// Issue 29's features, a few voxels each at R = 128 (a voxel is about 0.015 of these parts),
// with the points' true normals.
TEST_F(ReconstructParts, PlateWithPocketAndDimple) {
  truth_ = cad::GtPrimitives::PerPrimitive;
  TopoDS_Shape plate = cad::test::makeBox(1.2, 0.9, 0.2);
  plate = BRepAlgoAPI_Cut(plate, BRepPrimAPI_MakeBox(gp_Pnt(0.15, 0.2, 0.12), gp_Pnt(0.55, 0.7, 0.3)).Shape()).Shape();
  plate = BRepAlgoAPI_Cut(plate, BRepPrimAPI_MakeSphere(gp_Pnt(0.9, 0.45, 0.26), 0.12).Shape()).Shape();
  const PartResult p = run(plate, "plate_pocket_dimple", nullptr, nullptr, {}, true);
  // The box's 6 planes, the pocket's floor and 4 walls (5 voxels tall: no cell of their own,
  // the residue RANSAC finds them) and the dimple's sphere. Before the residue's RANSAC took
  // the simplest type first, two 90-degree cones each spanned two walls and their corner.
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 11}, {"sphere", 1}}));
  EXPECT_EQ(curveTypes(p.reconstruction), (std::map<std::string, int>{{"circle", 1}, {"line", 24}}));
  expectScores(p, 0.84);  // measured 0.850
  expectSolid(p, 12);
}

TEST_F(ReconstructParts, BoxWithThinTab) {
  truth_ = cad::GtPrimitives::PerPrimitive;
  TopoDS_Shape part = cad::test::makeBox(0.8, 0.8, 0.6);
  part = BRepAlgoAPI_Fuse(part, BRepPrimAPI_MakeBox(gp_Pnt(0.8, 0.2, 0.0), gp_Pnt(1.2, 0.6, 0.04)).Shape()).Shape();
  const PartResult p = run(part, "box_thin_tab", nullptr, nullptr, {}, true);
  // The box's 6 planes (its bottom the tab's too) and the tab's top and three sides; the tab
  // is 2.7 voxels thick, and its top and sides come from the completion.
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 10}}));
  EXPECT_GE(p.completion.added_surfaces, 1);
  EXPECT_TRUE(p.completion.unexplained.empty()) << p.solid.status;
  expectSolid(p, 10);
}

TEST_F(ReconstructParts, ShaftWithRingGroove) {
  truth_ = cad::GtPrimitives::PerPrimitive;
  TopoDS_Shape shaft = cad::test::makeCylinder(0.3, 1.2);
  const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0.55), gp::DZ()), 0.4, 0.06).Shape();
  const TopoDS_Shape inner = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0.55), gp::DZ()), 0.25, 0.06).Shape();
  shaft = BRepAlgoAPI_Cut(shaft, BRepAlgoAPI_Cut(outer, inner).Shape()).Shape();
  const PartResult p = run(shaft, "shaft_groove", nullptr, nullptr, {}, true);
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 2}, {"plane", 4}}));
  expectSolid(p, 7);
}

// At noise the boundary cuts cells across edges, and each gets a surface of its own that the
// faces beside it explain (fit/absorb_fragments.cpp). Here the ground truth's boundary
// around each vertical edge of a box is replaced by a tube 6 voxels out, so the nodes around
// the edge form one cell across it; at 1 % noise it is fitted as its own surface (measured
// without the absorption: 12 surfaces, F1 S 0.53; with it 0.80). Absorbed, the box is 6 planes again.
TEST_F(ReconstructParts, EdgeCellsAtNoiseAreAbsorbedByTheFaces) {
  noise_ = 0.01;
  const TopoDS_Shape box = cad::test::makeBox(1.0, 0.8, 0.6);
  const CanonicalFrame frame = cad::extractGroundTruth(box).frame;
  std::vector<Vec3d> edges;  // (x, y) of the vertical edges, canonical
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 0.8}) edges.push_back(frame.toCanonical(Vec3d(x, y, 0.3)));
  const PartResult p = run(box, "box_edge_cells", [&](BoundaryMask& mask) {
    const int R = mask.resolution;
    const double voxel = 2.0 / (R - 1);
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < R; ++j) {
        const double x = -1.0 + i * voxel, y = -1.0 + j * voxel;
        double nearest = 1e9;
        for (const Vec3d& e : edges) nearest = std::min(nearest, std::hypot(x - e.x(), y - e.y()));
        if (nearest > 7 * voxel) continue;
        for (int k = 0; k < R; ++k) {
          const double z = -1.0 + k * voxel;
          const bool inside_height = z > edges[0].z() - 0.28 * frame.scale && z < edges[0].z() + 0.28 * frame.scale;
          if (inside_height) mask.data[(size_t(i) * R + j) * R + k] = nearest > 6 * voxel;
        }
      }
  });
  EXPECT_GE(p.reconstruction.absorbed_fragments, 1);
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"plane", 6}}));
  EXPECT_TRUE(p.solid.valid) << p.solid.status;
  EXPECT_NEAR(p.solid.volume / p.cad_volume, 1.0, 0.02);
}

// A disc with four holes as thin as synthetic 110002 (7.5 sigma at 1 % noise, 7.6 voxels at
// R = 128), denoised as reconstruct denoises it. Most of a hole's wall lies within the
// input's 3 sigma of the two flat faces, so the absorption at the input's noise took the holes'
// cylinders for fragments of the planes: 3 surfaces, the holes filled, +68 % volume, and on
// 110002 at R = 256 two planes and no solid even with the ground-truth boundary. Their own
// surfaces fit them 3.4-7.1 times closer than the planes (fit/absorb_fragments.cpp), so they stay.
TEST_F(ReconstructParts, ThinDiscHolesAtNoiseAreNotAbsorbed) {
  noise_ = 0.01;
  denoise_ = true;
  TopoDS_Shape disc = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp::DZ()), 1.0, 0.217).Shape();
  disc = BRepAlgoAPI_Cut(disc, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -0.1), gp::DZ()), 0.3, 0.5).Shape()).Shape();
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3;
    const gp_Pnt at(0.65 * std::cos(a), 0.65 * std::sin(a), -0.1);
    disc = BRepAlgoAPI_Cut(disc, BRepPrimAPI_MakeCylinder(gp_Ax2(at, gp::DZ()), 0.15, 0.5).Shape()).Shape();
  }
  const PartResult p = run(disc, "thin_disc_noise");
  EXPECT_EQ(surfaceTypes(p.reconstruction), (std::map<std::string, int>{{"cylinder", 5}, {"plane", 2}}));
  EXPECT_TRUE(p.solid.valid) << p.solid.status;
  EXPECT_NEAR(p.solid.volume / p.cad_volume, 1.0, 0.03);
}

}  // namespace
}  // namespace nvd
