// The B-Rep solid from fitted surfaces (fit/brep/build_solid.h): exact CAD shapes built with OCC,
// their exact surfaces from the ground truth, an occupancy grid from an exact inside test
// with an unknown band near the surface (what fit/brep/solid_occupancy.h gives from a UDF).
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax2.hxx>
#include <gp_Lin.hxx>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>

#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "cad/read_shape.h"
#include "core/error.h"
#include "core/kd_tree.h"
#include "cad/sample_surface.h"
#include "fit/brep/build_solid.h"
#include "fit/brep/shape_measures.h"
#include "fit/brep/solid_occupancy.h"
#include "fit/brep/write_brep_mesh.h"
#include "fit/output/write_step.h"
#include "io/ply.h"

namespace nvd::fit {
namespace {

using Clock = std::chrono::steady_clock;

std::optional<Surface> toSurface(const cad::GtSurface& g) {
  Surface s;
  s.type = g.type;
  s.location = g.location;
  s.axis = g.axis;
  s.x_direction = g.x_direction;
  s.radius = g.radius;
  s.minor_radius = g.minor_radius;
  switch (g.type) {
    case SurfaceType::Plane:
    case SurfaceType::Cylinder:
    case SurfaceType::Sphere:
    case SurfaceType::Torus: break;
    case SurfaceType::Cone:
      s.location = g.apex;
      s.semi_angle = std::abs(g.semi_angle);
      if (g.semi_angle < 0) s.axis = -g.axis;
      s.radius = 0;
      break;
    default: return std::nullopt;
  }
  orthonormalizeFrame(s);
  return s;
}

// Exact inside/outside of `shape` at the grid nodes, a row along z at a time (parity of the
// crossings; a row with an odd count, a grazing line, is classified node by node), then
// every node within `band` nodes (Chebyshev) of a node of the other side is unknown.
Grid3<int8_t> occupancyOfShape(const TopoDS_Shape& shape, int R, int band) {
  Grid3<int8_t> side(R, 1, kOutside);
  IntCurvesFace_ShapeIntersector hits;
  hits.Load(shape, 1e-9);
  BRepClass3d_SolidClassifier classifier(shape);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j) {
      const double x = gridNodeCoordinate(i, R), y = gridNodeCoordinate(j, R);
      hits.Perform(gp_Lin(gp_Pnt(x, y, 0), gp_Dir(0, 0, 1)), -10, 10);
      std::vector<double> w;
      for (int n = 1; n <= hits.NbPnt(); ++n) w.push_back(hits.WParameter(n));
      std::sort(w.begin(), w.end());
      w.erase(std::unique(w.begin(), w.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), w.end());
      for (int k = 0; k < R; ++k) {
        const double z = gridNodeCoordinate(k, R);
        bool in;
        if (w.size() % 2 == 0) {
          in = (std::lower_bound(w.begin(), w.end(), z) - w.begin()) % 2 == 1;
        } else {
          classifier.Perform(gp_Pnt(x, y, z), 1e-9);
          in = classifier.State() == TopAbs_IN;
        }
        side.at(i, j, k) = in ? kInside : kOutside;
      }
    }
  Grid3<int8_t> occ = side;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const int8_t v = side.at(i, j, k);
        bool near = false;
        for (int a = std::max(0, i - band); a <= std::min(R - 1, i + band) && !near; ++a)
          for (int b = std::max(0, j - band); b <= std::min(R - 1, j + band) && !near; ++b)
            for (int c = std::max(0, k - band); c <= std::min(R - 1, k + band); ++c)
              if (side.at(a, b, c) != v) {
                near = true;
                break;
              }
        if (near) occ.at(i, j, k) = kUnknown;
      }
  return occ;
}

struct Case {
  cad::GroundTruth gt;
  std::vector<Surface> surfaces;
  Grid3<int8_t> occupancy;
  double volume = 0;  // canonical
  int faces = 0;
};

Case makeCase(const TopoDS_Shape& user_shape, int R = 40, int band = 2) {
  Case c;
  c.gt = cad::extractGroundTruth(user_shape);
  for (const auto& g : c.gt.surfaces) {
    const auto s = toSurface(g);
    EXPECT_TRUE(s.has_value()) << "surface kind " << g.kind;
    if (s) c.surfaces.push_back(*s);
  }
  c.occupancy = occupancyOfShape(c.gt.shape, R, band);
  c.volume = volumeOf(c.gt.shape);
  c.faces = countOf(c.gt.shape, TopAbs_FACE);
  return c;
}

double relError(double v, double truth) { return std::abs(v - truth) / truth; }

// The result agrees with an independent check of its shape (never a false "valid").
void expectHonest(const SolidResult& r) {
  const SolidCheck c = checkSolid(r.shape);
  if (r.valid) {
    EXPECT_TRUE(c.valid) << c.problem;
    EXPECT_EQ(c.solids, r.solids);
    EXPECT_GT(c.volume, 0);
    EXPECT_TRUE(BRepCheck_Analyzer(r.shape).IsValid());
    EXPECT_EQ(r.status.rfind("ok", 0), 0u) << r.status;
  } else {
    EXPECT_NE(r.status.rfind("ok", 0), 0u) << r.status;
    EXPECT_FALSE(r.status.empty());
  }
}

SolidResult run(const char* name, const Case& c, const SolidOptions& options = {}, const PointCloud& points = {},
                const std::vector<Surface>* surfaces = nullptr) {
  const SolidResult r = buildSolid(surfaces ? *surfaces : c.surfaces, c.occupancy, points, options);
  std::printf("[%s] %s: valid=%d faces=%d (truth %d) cells=%d inside=%d unlabelled=%d snapped=%d repairs=%d "
              "volume err=%.3g%% %.3fs unified=%d\n",
              name, r.status.c_str(), int(r.valid), r.faces, c.faces, r.cells, r.inside_cells, r.unlabelled_cells,
              r.snapped, r.repairs, 100 * relError(r.volume, c.volume), r.seconds, int(r.unified));
  expectHonest(r);
  return r;
}

void printStages(const SolidResult& r) {
  std::printf("   stages:");
  for (const auto& [name, sec] : r.stage_seconds) std::printf(" %s %.3f", name.c_str(), sec);
  std::printf("\n");
}

void expectSolid(const SolidResult& r, const Case& c, double tol = 0.01) {
  printStages(r);
  EXPECT_TRUE(r.valid) << r.status;
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.faces, c.faces);
  EXPECT_LT(relError(r.volume, c.volume), tol) << r.volume << " vs " << c.volume;
}

// Planes normal to x, y and z at the given offsets along each axis.
std::vector<Surface> axisPlanes(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z) {
  const std::vector<double>* offsets[3] = {&x, &y, &z};
  std::vector<Surface> planes;
  for (int axis = 0; axis < 3; ++axis)
    for (double v : *offsets[axis]) {
      Surface s;
      s.axis = Vec3d::Unit(axis);
      s.location = v * Vec3d::Unit(axis);
      orthonormalizeFrame(s);
      planes.push_back(s);
    }
  return planes;
}

TopoDS_Shape boxWithVerticalFillets() {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(4, 3, 2).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(box, TopAbs_EDGE, edges);
  for (int e = 1; e <= edges.Extent(); ++e) {
    const TopoDS_Edge edge = TopoDS::Edge(edges(e));
    const gp_Pnt a = BRep_Tool::Pnt(TopExp::FirstVertex(edge)), b = BRep_Tool::Pnt(TopExp::LastVertex(edge));
    if (std::abs(a.Z() - b.Z()) > 1) fillet.Add(0.5, edge);
  }
  fillet.Build();
  return fillet.Shape();
}

TopoDS_Shape plateWithHoles(double thickness) {
  TopoDS_Shape plate = BRepPrimAPI_MakeBox(4, 3, thickness).Shape();
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{1.0, 1.5}, {3.0, 1.2}}) {
    const TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, -1), gp_Dir(0, 0, 1)), 0.4, thickness + 2).Shape();
    plate = BRepAlgoAPI_Cut(plate, hole).Shape();
  }
  return plate;
}

// ---- exact shapes -----------------------------------------------------------------------

TEST(BuildSolid, Box) {
  const Case c = makeCase(BRepPrimAPI_MakeBox(3, 2, 1).Shape());
  const SolidResult r = run("box", c);
  expectSolid(r, c);
  EXPECT_EQ(r.cells, 27);  // six planes split the padded box 3 x 3 x 3
  EXPECT_EQ(r.inside_cells, 1);
}

TEST(BuildSolid, Cylinder) {
  const Case c = makeCase(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape());
  expectSolid(run("cylinder", c), c);
}

TEST(BuildSolid, BoxWithFillets) {
  const Case c = makeCase(boxWithVerticalFillets());
  ASSERT_EQ(c.faces, 10);
  expectSolid(run("filleted box", c), c);
}

// Input points on the exact surfaces, with outward normals or without.
PointCloud scanPoints(const Case& c, size_t count, bool normals) {
  const cad::PoissonPoints poisson = cad::poissonDiskPoints(c.gt, count, 7);
  PointCloud points;
  for (size_t i = 0; i < poisson.samples.size(); ++i) {
    points.points.push_back(poisson.samples.points[i].cast<float>());
    if (normals) points.normals.push_back(poisson.samples.normals[i].cast<float>());
  }
  return points;
}

TEST(BuildSolid, PlateWithHoles) {
  const Case c = makeCase(plateWithHoles(1.0), 48);
  ASSERT_EQ(c.faces, 8);
  // The holes are 6 voxels across: the band leaves (almost) no outside node in them, so
  // the grid alone has nothing to say there and the area term fills them. Known gap: the
  // goal is a status that reports this solid as wrong (the holes' two cylinders get no face),
  // but it says "ok": a valid solid of 6 faces for 8, 9.1 % over the volume (measured). This
  // pins that, so a change in either direction shows; with a status that reports it, assert
  // the report here instead.
  const SolidResult grid_only = run("plate with holes, grid only", c);
  std::printf("KNOWN GAP (goal: the status reports the filled holes): status '%s', %d faces for %d, volume %+.1f %%\n",
              grid_only.status.c_str(), grid_only.faces, c.faces, 100 * (grid_only.volume / c.volume - 1));
  RecordProperty("known_gap", "grid-only plate with holes: status says ok for a solid without its holes");
  EXPECT_TRUE(grid_only.valid);
  EXPECT_EQ(grid_only.status.rfind("ok", 0), 0u) << grid_only.status;
  EXPECT_EQ(grid_only.faces, 6);
  EXPECT_NEAR(grid_only.volume / c.volume - 1, 0.0914, 0.003);
  // Points without normals mark the hole walls as covered: their area costs nothing.
  expectSolid(run("plate with holes, unoriented points", c, {}, scanPoints(c, 5000, false)), c);
  expectSolid(run("plate with holes, oriented points", c, {}, scanPoints(c, 5000, true)), c);
}

// What the pipeline has: a UDF (here the distance and direction to the nearest of dense
// exact surface samples), its occupancy by the far-node rule, and a scan without normals.
struct PipelineInput {
  UdfGrid udf;
  Grid3<int8_t> occupancy;
  PointCloud points;  // oriented: UDF view points + the scan
};

PipelineInput pipelineInput(const Case& c, int R, size_t scan_points) {
  PipelineInput in;
  const cad::PrimitiveSamples dense = cad::sampleSurfaces(c.gt, 40000.0, 3);
  std::vector<Vec3f> samples;
  for (const Vec3d& p : dense.points) samples.push_back(p.cast<float>());
  const KdTree tree(samples);
  in.udf = UdfGrid(R, 4, 0.f);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const Vec3f x = in.udf.position(i, j, k).cast<float>();
        const auto [d2, idx] = tree.nearest(x);
        const float d = std::sqrt(d2);
        const Vec3f g = d > 0 ? Vec3f((samples[idx] - x) / d) : Vec3f(1, 0, 0);
        in.udf.at(i, j, k, 0) = d;
        for (int a = 0; a < 3; ++a) in.udf.at(i, j, k, 1 + a) = g[a];
      }
  in.occupancy = solidOccupancy(in.udf);
  in.points = orientedSurfacePoints(in.udf, in.occupancy, scanPoints(c, scan_points, false));
  return in;
}

TEST(BuildSolid, Flange) {
  const std::string path = "samples/flange-110004.step";
  // The fixture is part of the repository: a missing one is a failure, not a skip.
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " not found (ctest runs from the repository root)";
  Case c = makeCase(cad::readShape(path), 80);
  const OccupancyCounts n = countOccupancy(c.occupancy);
  std::printf("flange occupancy (exact, band 2): %zu inside, %zu outside, %zu unknown\n", n.inside, n.outside, n.unknown);
  const SolidResult grid_only = run("flange, grid only", c);
  // Its plate is a few voxels thick: the band leaves few inside nodes and the small holes
  // none outside, so the grid alone gives a wrong solid (reported as valid, it is one).
  if (grid_only.valid) {
    EXPECT_GT(relError(grid_only.volume, c.volume), 0.01);
  }
  const auto t0 = Clock::now();
  const PipelineInput in = pipelineInput(c, 80, 10000);
  std::printf("flange UDF + occupancy + %zu oriented points: %.2fs\n", in.points.size(),
              std::chrono::duration<double>(Clock::now() - t0).count());
  c.occupancy = in.occupancy;
  const SolidResult r = run("flange, UDF occupancy + oriented points", c, {}, in.points);
  expectSolid(r, c);
  for (int s : r.face_surfaces) EXPECT_GE(s, 0);
  // The cells and the votes' point-in-cell tests on one thread: the same solid.
  SolidOptions one_thread;
  one_thread.parallel_votes = false;
  const SolidResult serial = run("flange, one thread", c, one_thread, in.points);
  EXPECT_EQ(serial.status, r.status);
  EXPECT_EQ(serial.faces, r.faces);
  EXPECT_EQ(serial.inside_cells, r.inside_cells);
  EXPECT_EQ(serial.volume, r.volume);
  EXPECT_EQ(serial.face_surfaces, r.face_surfaces);
  for (size_t i = 0; i < c.surfaces.size(); ++i)
    if (std::find(r.face_surfaces.begin(), r.face_surfaces.end(), int(i)) == r.face_surfaces.end())
      std::printf("  surface %zu (%s r=%.4f R=%.4f) has no face\n", i, surfaceTypeName(c.surfaces[i].type),
                  c.surfaces[i].minor_radius, c.surfaces[i].radius);
}

TEST(BuildSolid, FullyFilletedBox) {
  // Every edge rounded: 6 planes, 12 cylinders, 8 corner blends.
  TopoDS_Shape box = BRepPrimAPI_MakeBox(10, 10, 10).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) fillet.Add(2.0, TopoDS::Edge(ex.Current()));
  fillet.Build();
  const cad::GroundTruth gt = cad::extractGroundTruth(fillet.Shape());
  for (const auto& s : gt.surfaces)
    if (!toSurface(s)) GTEST_SKIP() << "corner blends are " << s.kind << ", not analytic";
  const Case c = makeCase(fillet.Shape(), 40);
  expectSolid(run("fully filleted box", c), c);
}

// ---- traps --------------------------------------------------------------------------------

TEST(BuildSolid, ThinPlateNeedsOrientedPoints) {
  // 0.25 thick in 4 x 3: about 1.6 voxels at R = 40, so no node is inside beyond the band.
  Case c = makeCase(BRepPrimAPI_MakeBox(4, 3, 0.25).Shape(), 40);
  EXPECT_EQ(countOccupancy(c.occupancy).inside, 0u);
  const SolidResult none = run("thin plate, grid only", c);
  EXPECT_FALSE(none.valid);
  const PointCloud points = scanPoints(c, 4000, true);
  expectSolid(run("thin plate, oriented points", c, {}, points), c);
  const PipelineInput in = pipelineInput(c, 40, 4000);
  c.occupancy = in.occupancy;
  expectSolid(run("thin plate, UDF occupancy + UDF-oriented scan", c, {}, in.points), c);
}

TEST(BuildSolid, FilletGapIsSnapped) {
  const Case c = makeCase(boxWithVerticalFillets());
  const double h = gridSpacing(c.occupancy.resolution);
  std::vector<Surface> moved = c.surfaces;
  int cylinders = 0;
  for (Surface& s : moved)
    if (s.type == SurfaceType::Cylinder) {
      // Away from the corner (outwards, a gap) or into the planes, alternately.
      const Vec3d out = Vec3d(s.location.x(), s.location.y(), 0).normalized();
      s.location += (cylinders++ % 2 ? -0.3 : 0.4) * h * out;
    }
  ASSERT_EQ(cylinders, 4);
  const SolidResult snapped = run("filleted box, fillets off by 0.3-0.4 voxel", c, {}, {}, &moved);
  expectSolid(snapped, c);
  EXPECT_EQ(snapped.snapped, 4);
  SolidOptions no_snap;
  no_snap.snap_voxels = 0;
  const SolidResult raw = run("same, no snapping", c, no_snap, {}, &moved);
  // Reported either way; the fillets that miss their planes vanish or leave a wrong solid.
  if (raw.valid) {
    EXPECT_TRUE(raw.faces != c.faces || relError(raw.volume, c.volume) > 1e-4);
  }
}

TEST(BuildSolid, EdgeContactIsRepaired) {
  // Two unit cubes in a 2 x 2 x 1 block that touch only along the edge x = y = 0: a
  // non-manifold union. Occupancy says inside for both.
  const int R = 41;
  Grid3<int8_t> occ(R, 1, kOutside);
  auto inCube = [](const Vec3d& p, const Vec3d& lo) {
    return (p.array() > lo.array()).all() && (p.array() < (lo + Vec3d::Constant(0.5)).array()).all();
  };
  const Vec3d lo_a(-0.5, -0.5, -0.25), lo_b(0.0, 0.0, -0.25);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const Vec3d p = occ.position(i, j, k);
        occ.at(i, j, k) = inCube(p, lo_a) || inCube(p, lo_b) ? kInside : kOutside;
      }
  const std::vector<Surface> planes = axisPlanes({-0.5, 0.0, 0.5}, {-0.5, 0.0, 0.5}, {-0.25, 0.25});
  const SolidResult r = buildSolid(planes, occ, {}, {});
  std::printf("[edge contact] %s: valid=%d faces=%d cells=%d inside=%d repairs=%d volume=%.4f %.3fs\n",
              r.status.c_str(), int(r.valid), r.faces, r.cells, r.inside_cells, r.repairs, r.volume, r.seconds);
  expectHonest(r);
  // The repair flips one of the two cubes' cells to outside: one cube remains (0.125 of the
  // 0.25 the two hold), a manifold solid of 6 faces holding exactly one cube's centre.
  EXPECT_TRUE(r.valid) << r.status;
  EXPECT_EQ(r.repairs, 1);
  EXPECT_EQ(r.status, "ok; flipped 1 cells at non-manifold edges");
  EXPECT_EQ(r.faces, 6);
  EXPECT_NEAR(r.volume, 0.125, 1e-6);
  int centres_inside = 0;
  for (const Vec3d& lo : {lo_a, lo_b}) {
    const Vec3d centre = lo + Vec3d::Constant(0.25);
    BRepClass3d_SolidClassifier classifier(r.shape, gp_Pnt(centre.x(), centre.y(), centre.z()), 1e-7);
    centres_inside += classifier.State() == TopAbs_IN;
  }
  EXPECT_EQ(centres_inside, 1);
}

TEST(BuildSolid, HollowBoxHasTwoShells) {
  // A cube with a cubic cavity: the inside cells' boundary is two shells, the outer one and
  // the cavity's, which the boundary-shell path puts into one solid.
  const int R = 41;
  Grid3<int8_t> occ(R, 1, kOutside);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const double m = occ.position(i, j, k).cwiseAbs().maxCoeff();
        occ.at(i, j, k) = m < 0.5 && m > 0.25 ? kInside : kOutside;
      }
  const std::vector<Surface> planes = axisPlanes({-0.5, -0.25, 0.25, 0.5}, {-0.5, -0.25, 0.25, 0.5},
                                                {-0.5, -0.25, 0.25, 0.5});
  const SolidResult r = buildSolid(planes, occ, {}, {});
  std::printf("[hollow box] %s: valid=%d faces=%d cells=%d inside=%d volume=%.4f %s %.3fs\n", r.status.c_str(),
              int(r.valid), r.faces, r.cells, r.inside_cells, r.volume, r.construction.c_str(), r.seconds);
  expectHonest(r);
  EXPECT_TRUE(r.valid) << r.status;
  EXPECT_EQ(r.faces, 12);
  EXPECT_NEAR(r.volume, 1.0 - 0.125, 1e-6);
  EXPECT_EQ(r.construction, "arrangement (boundary shell)");
  EXPECT_EQ(r.solids, 1);
}

// Two boxes apart (a part of two bodies). With input points on both, both are kept as solids
// of one result; with points on one only, the other is an inside region the input does not
// show (like the tube of a fillet's full torus) and is dropped, and the status says so.
TEST(BuildSolid, SeparateBodiesNeedInputPoints) {
  TopoDS_Compound two;
  BRep_Builder builder;
  builder.MakeCompound(two);
  const TopoDS_Shape a = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 2, 2, 1).Shape();
  const TopoDS_Shape b = BRepPrimAPI_MakeBox(gp_Pnt(3, 0, 0), 1.5, 2, 1).Shape();
  builder.Add(two, a);
  builder.Add(two, b);
  const Case c = makeCase(two, 48);
  ASSERT_EQ(c.faces, 12);
  const PointCloud all = scanPoints(c, 6000, true);
  const SolidResult both = run("two bodies, points on both", c, {}, all);
  EXPECT_TRUE(both.valid) << both.status;
  EXPECT_EQ(both.solids, 2);
  EXPECT_LT(relError(both.volume, c.volume), 0.01);
  EXPECT_EQ(solidSummary(both).rfind("2 valid closed solids", 0), 0u) << solidSummary(both);

  // The first body's points only: x below the gap's middle (in canonical coordinates).
  const double gap_x = 0.5 * (c.gt.frame.toCanonical(Vec3d(2, 0, 0)).x() + c.gt.frame.toCanonical(Vec3d(3, 0, 0)).x());
  PointCloud first;
  for (size_t i = 0; i < all.size(); ++i)
    if (all.points[i].x() < gap_x) first.points.push_back(all.points[i]), first.normals.push_back(all.normals[i]);
  const SolidResult one = run("two bodies, points on one", c, {}, first);
  EXPECT_TRUE(one.valid) << one.status;
  EXPECT_EQ(one.solids, 1);
  EXPECT_LT(relError(one.volume, volumeOf(a) * std::pow(c.gt.frame.scale, 3)), 0.01);
  EXPECT_NE(one.status.find("dropped 1"), std::string::npos) << one.status;
}

// Faces bounded to their supports (each face's own samples) give the same solid from a
// smaller arrangement than whole planes: a staircase's treads and risers no longer cut the
// whole part.
TopoDS_Shape staircase() {
  BRepBuilderAPI_MakePolygon profile;
  for (const auto& [x, z] : std::vector<std::pair<double, double>>{{0, 0}, {6, 0}, {6, 1}, {4, 1}, {4, 2}, {2, 2}, {2, 3}, {0, 3}})
    profile.Add(gp_Pnt(x, 0, z));
  profile.Close();
  return BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(profile.Wire()).Face(), gp_Vec(0, 2, 0)).Shape();
}

TEST(BuildSolid, LocalFacesGiveTheSameSolidFromFewerCells) {
  const Case c = makeCase(staircase(), 48);
  ASSERT_EQ(c.faces, 10);
  const PointCloud points = scanPoints(c, 5000, true);
  std::vector<std::vector<Vec3d>> supports(c.surfaces.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3d p = points.points[i].cast<double>();
    size_t best = 0;
    for (size_t s = 1; s < c.surfaces.size(); ++s)
      if (surfaceDistance(c.surfaces[s], p) < surfaceDistance(c.surfaces[best], p)) best = s;
    supports[best].push_back(p);
  }
  SolidOptions whole;
  whole.local_faces = false;
  const SolidResult full = run("staircase, whole faces", c, whole, points);
  const SolidResult local = buildSolid(c.surfaces, c.occupancy, points, {}, supports);
  std::printf("[staircase, local faces] %s: cells %d (whole faces: %d)\n", local.status.c_str(), local.cells, full.cells);
  expectHonest(local);
  expectSolid(local, c);
  EXPECT_LT(local.cells, full.cells);
}

// More surfaces than the arrangement may take (a part of hundreds of faces; here a box's six
// against a cap of five): no arrangement is tried, and the status names the limit.
TEST(BuildSolid, TooManySurfacesIsALimitNotACrash) {
  const Case c = makeCase(BRepPrimAPI_MakeBox(3, 2, 1).Shape());
  SolidOptions capped;
  capped.max_surfaces = 5;
  const SolidResult r = buildSolid(c.surfaces, c.occupancy, {}, capped);
  expectHonest(r);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.status, "too many surfaces for the arrangement (6 > 5): no solid tried");
  EXPECT_LT(r.seconds, 1.0);
}

TEST(BuildSolid, MissingOrPerturbedSurfacesAreReported) {
  const Case c = makeCase(plateWithHoles(1.0), 48);
  const PointCloud points = scanPoints(c, 5000, false);
  // A hole's cylinder missing: a valid solid, but without that hole.
  std::vector<Surface> no_hole;
  bool dropped = false;
  for (const Surface& s : c.surfaces)
    if (s.type == SurfaceType::Cylinder && !dropped) dropped = true;
    else no_hole.push_back(s);
  const SolidResult a = run("plate, a hole's cylinder missing", c, {}, points, &no_hole);
  EXPECT_TRUE(a.valid);
  EXPECT_EQ(a.faces, 7);
  EXPECT_GT(relError(a.volume, c.volume), 0.02);
  // The top plane missing: the plate's cells run up into the padded box's, no cell's votes
  // make it inside, and the status says so (no solid; measured: no cell of 22 is inside).
  std::vector<Surface> no_top;
  double top = -1e9;
  for (const Surface& s : c.surfaces)
    if (s.type == SurfaceType::Plane && std::abs(s.axis.z()) > 0.99) top = std::max(top, s.location.z());
  for (const Surface& s : c.surfaces)
    if (!(s.type == SurfaceType::Plane && std::abs(s.axis.z()) > 0.99 && std::abs(s.location.z() - top) < 1e-9))
      no_top.push_back(s);
  ASSERT_EQ(no_top.size() + 1, c.surfaces.size());
  const SolidResult b = run("plate, top plane missing", c, {}, points, &no_top);
  EXPECT_FALSE(b.valid);
  EXPECT_EQ(b.faces, 0);
  EXPECT_EQ(b.status.rfind("no cell of ", 0), 0u) << b.status;
  EXPECT_NE(b.status.find(" is inside"), std::string::npos) << b.status;
  // A side plane tilted by 3 degrees: still a solid, a wrong volume.
  std::vector<Surface> tilted = c.surfaces;
  for (Surface& s : tilted)
    if (s.type == SurfaceType::Plane && std::abs(s.axis.x()) > 0.99) {
      s.axis = Eigen::AngleAxisd(3 * M_PI / 180, Vec3d::UnitZ()) * s.axis;
      orthonormalizeFrame(s);
      break;
    }
  const SolidResult t = run("plate, a side plane tilted 3 degrees", c, {}, points, &tilted);
  EXPECT_TRUE(t.valid);
  EXPECT_GT(relError(t.volume, c.volume), 0.005);
  // No surfaces at all, and an all-outside grid.
  const std::vector<Surface> none;
  const SolidResult e = run("no surfaces", c, {}, {}, &none);
  EXPECT_FALSE(e.valid);
  EXPECT_FALSE(buildSolid(c.surfaces, Grid3<int8_t>(16, 1, kOutside), {}, {}).valid);
}

// ---- writers ----------------------------------------------------------------------------

TEST(BuildSolid, StepRoundTripAndMesh) {
  const Case c = makeCase(boxWithVerticalFillets());
  const SolidResult r = buildSolid(c.surfaces, c.occupancy, {}, {});
  ASSERT_TRUE(r.valid) << r.status;
  const auto dir = std::filesystem::temp_directory_path() / ("nvd_build_solid_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string step = (dir / "model.step").string(), ply = (dir / "model_mesh.ply").string();
  writeStep(step, r.shape, c.gt.frame);
  const TopoDS_Shape back = cad::readShape(step);
  const SolidCheck check = checkSolid(back);
  EXPECT_TRUE(check.valid) << check.problem;
  EXPECT_EQ(check.faces, r.faces);
  const double user_volume = r.volume / std::pow(c.gt.frame.scale, 3);
  EXPECT_NEAR(check.volume, user_volume, 1e-6 * user_volume);
  EXPECT_NEAR(check.volume, 4 * 3 * 2 - 4 * (0.25 - M_PI * 0.25 / 4) * 2, 1e-3);
  writeBRepMeshPly(ply, r.shape, c.gt.frame, r.face_surfaces);
  const TriangleMesh mesh = io::readPlyMesh(ply);
  EXPECT_GT(mesh.triangles.size(), 50u);
  const io::PlyHeaderInfo info = io::readPlyHeaderInfo(ply);
  EXPECT_NE(std::find(info.vertex_properties.begin(), info.vertex_properties.end(), "red"), info.vertex_properties.end());
  // The mesh is in user units: inside the original 4 x 3 x 2 box.
  for (const Vec3f& v : mesh.vertices) {
    EXPECT_GT(v.x(), -1e-3);
    EXPECT_LT(v.z(), 2 + 1e-3);
  }
  for (int s : r.face_surfaces) EXPECT_GE(s, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nvd::fit
