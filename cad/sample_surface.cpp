#include "cad/sample_surface.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopLoc_Location.hxx>
#include <algorithm>
#include <cmath>
#include <random>
#include <tbb/parallel_for.h>

namespace nvd::cad {
namespace {

struct SurfacePoint {
  Vec3d point;
  Vec3d normal;
  double area_element;
};

SurfacePoint evaluate(const BRepAdaptor_Surface& surface, double u, double v, bool reversed) {
  gp_Pnt p;
  gp_Vec su, sv;
  surface.D1(u, v, p, su, sv);
  gp_Vec n = su.Crossed(sv);
  const double j = n.Magnitude();
  Vec3d normal = j > 0 ? Vec3d(Vec3d(n.X(), n.Y(), n.Z()) / j) : Vec3d(Vec3d::Zero());
  if (reversed) normal = -normal;
  return {{p.X(), p.Y(), p.Z()}, normal, j};
}

bool sampleFromTriangulation(const TopoDS_Face& face, size_t count, int primitive, std::mt19937_64& rng,
                             PrimitiveSamples& out) {
  TopLoc_Location loc;
  const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(face, loc);
  if (tri.IsNull() || tri->NbTriangles() == 0 || !tri->HasUVNodes()) return false;
  const gp_Trsf trsf = loc.Transformation();
  std::vector<double> cumulative(tri->NbTriangles());
  double total = 0.0;
  for (int t = 1; t <= tri->NbTriangles(); ++t) {
    int a, b, c;
    tri->Triangle(t).Get(a, b, c);
    const gp_Pnt pa = tri->Node(a).Transformed(trsf), pb = tri->Node(b).Transformed(trsf),
                 pc = tri->Node(c).Transformed(trsf);
    total += 0.5 * gp_Vec(pa, pb).Crossed(gp_Vec(pa, pc)).Magnitude();
    cumulative[t - 1] = total;
  }
  if (!(total > 0.0)) return false;
  BRepAdaptor_Surface surface(face);
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (size_t i = 0; i < count; ++i) {
    const double r = uniform(rng) * total;
    const int t = int(std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin()) + 1;
    int a, b, c;
    tri->Triangle(std::min(t, tri->NbTriangles())).Get(a, b, c);
    double s1 = uniform(rng), s2 = uniform(rng);
    if (s1 + s2 > 1.0) {
      s1 = 1.0 - s1;
      s2 = 1.0 - s2;
    }
    const gp_Pnt2d ua = tri->UVNode(a), ub = tri->UVNode(b), uc = tri->UVNode(c);
    const double u = ua.X() + s1 * (ub.X() - ua.X()) + s2 * (uc.X() - ua.X());
    const double v = ua.Y() + s1 * (ub.Y() - ua.Y()) + s2 * (uc.Y() - ua.Y());
    const SurfacePoint sp = evaluate(surface, u, v, reversed);
    out.points.push_back(sp.point);
    out.normals.push_back(sp.normal);
    out.primitive.push_back(primitive);
  }
  return true;
}

void sampleByRejection(const TopoDS_Face& face, size_t count, int primitive, std::mt19937_64& rng,
                       PrimitiveSamples& out) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  BRepAdaptor_Surface surface(face);
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  double max_element = 0.0;
  constexpr int kProbe = 33;
  for (int i = 0; i < kProbe; ++i)
    for (int j = 0; j < kProbe; ++j)
      max_element = std::max(max_element, evaluate(surface, u0 + (u1 - u0) * i / (kProbe - 1),
                                                   v0 + (v1 - v0) * j / (kProbe - 1), reversed).area_element);
  if (!(max_element > 0.0)) return;
  max_element *= 1.25;  // the probe grid can miss the true maximum
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double tolerance = BRep_Tool::Tolerance(face);
  const size_t max_tries = 1000 * count + 10000;  // bounded: a sliver face must not hang us
  size_t accepted = 0;
  for (size_t tries = 0; accepted < count && tries < max_tries; ++tries) {
    const double u = u0 + (u1 - u0) * uniform(rng), v = v0 + (v1 - v0) * uniform(rng);
    const SurfacePoint sp = evaluate(surface, u, v, reversed);
    if (uniform(rng) * max_element > sp.area_element) continue;
    BRepClass_FaceClassifier classifier(face, gp_Pnt2d(u, v), tolerance);
    if (classifier.State() != TopAbs_IN) continue;
    out.points.push_back(sp.point);
    out.normals.push_back(sp.normal);
    out.primitive.push_back(primitive);
    ++accepted;
  }
}

}  // namespace

PrimitiveSamples sampleFace(const TopoDS_Face& face, size_t count, int primitive, uint64_t seed) {
  PrimitiveSamples out;
  std::mt19937_64 rng(seed);
  try {
    if (!sampleFromTriangulation(face, count, primitive, rng, out)) sampleByRejection(face, count, primitive, rng, out);
  } catch (const Standard_Failure&) {
    // An unevaluable face contributes no samples rather than aborting the whole part.
  }
  return out;
}

PrimitiveSamples sampleSurfaces(const GroundTruth& gt, double points_per_unit_area, uint64_t seed) {
  // Each face is sampled on its own, seeded by its index in the file and in the file's order,
  // so merged surfaces get exactly the samples their faces get unmerged, tagged with the
  // merged index.
  const std::vector<SurfaceFace> faces = facesOfSurfaces(gt);
  std::vector<PrimitiveSamples> per_face(faces.size());
  tbb::parallel_for(size_t(0), faces.size(), [&](size_t f) {
    const GtFace& face = *faces[f].face;
    const size_t count = std::max<size_t>(1, size_t(std::ceil(points_per_unit_area * face.area)));
    per_face[f] = sampleFace(face.face, count, faces[f].surface, seed * 1000003ull + uint64_t(face.index));
  });
  return concatenateSamples(per_face);
}

}  // namespace nvd::cad
