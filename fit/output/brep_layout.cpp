#include "fit/output/brep_layout.h"

#include <algorithm>
#include <map>
#include <set>

#include "cad/ground_truth.h"
#include "cad/sample_curve.h"
#include "cad/sample_surface.h"
#include "cad/same_geometry.h"
#include "core/error.h"

namespace nvd::fit {

namespace {

// The layout's curves: edges between faces of two different primitives, the edges on one
// curve between the same primitives taken as one (cad::onSameCurve, as the ground truth of
// primitives merges them: a circle the arrangement split into arcs is one circle). Returns
// each curve's primitives; curve_of_edge[e] is edge e's curve, -1 for an edge inside one
// primitive.
std::vector<std::set<int>> mergedCurves(const cad::GroundTruth& brep, const std::vector<int>& primitive_of_face,
                                        std::vector<int>& curve_of_edge) {
  curve_of_edge.assign(brep.curves.size(), -1);
  std::vector<std::set<int>> curve_surfaces;
  std::vector<int> first_edge;  // per curve, the edge whose geometry it has
  std::map<std::set<int>, std::vector<int>> curves_between;
  for (size_t e = 0; e < brep.curves.size(); ++e) {
    std::set<int> surfaces;
    for (int f : brep.curves[e].surfaces)
      if (primitive_of_face[f] >= 0) surfaces.insert(primitive_of_face[f]);
    if (surfaces.size() < 2) continue;
    std::vector<int>& candidates = curves_between[surfaces];
    for (int c : candidates)
      if (cad::onSameCurve(brep.curves[first_edge[c]], brep.curves[e])) curve_of_edge[e] = c;
    if (curve_of_edge[e] >= 0) continue;
    curve_of_edge[e] = int(curve_surfaces.size());
    candidates.push_back(curve_of_edge[e]);
    curve_surfaces.push_back(surfaces);
    first_edge.push_back(int(e));
  }
  return curve_surfaces;
}

}  // namespace

eval::EvaluationLayout brepLayout(const SolidResult& solid, const CanonicalFrame& frame, uint64_t seed) {
  const CanonicalFrame identity;
  const cad::GroundTruth brep = cad::extractGroundTruth(solid.shape, &identity);
  if (solid.face_surfaces.size() != brep.surfaces.size())
    throw Error("B-Rep layout: the solid's face map does not match its faces");
  // Fitted surface of each face -> compact primitive index.
  std::map<int, int> primitive_of_surface;
  std::vector<int> curve_of_edge;
  std::vector<int> primitive_of_face(brep.surfaces.size(), -1);
  for (size_t f = 0; f < brep.surfaces.size(); ++f) {
    const int s = solid.face_surfaces[f];
    if (s < 0) continue;  // a face of the padding box: not part of the part
    auto [it, fresh] = primitive_of_surface.emplace(s, int(primitive_of_surface.size()));
    primitive_of_face[f] = it->second;
  }
  eval::EvaluationLayout layout;
  auto user = [&](const Vec3d& p) -> Vec3f { return frame.toUser(p).cast<float>(); };
  layout.surfaces.resize(primitive_of_surface.size());
  const cad::PrimitiveSamples faces = cad::sampleSurfaces(brep, 10000.0, seed);
  for (size_t i = 0; i < faces.size(); ++i) {
    const int p = primitive_of_face[faces.primitive[i]];
    if (p >= 0) layout.surfaces[p].push_back(user(faces.points[i]));
  }
  const std::vector<std::set<int>> curve_surfaces = mergedCurves(brep, primitive_of_face, curve_of_edge);
  layout.curves.resize(curve_surfaces.size());
  const cad::PrimitiveSamples edges = cad::sampleCurves(brep, 1000.0);
  for (size_t i = 0; i < edges.size(); ++i) {
    const int c = curve_of_edge[edges.primitive[i]];
    if (c >= 0) layout.curves[c].push_back(user(edges.points[i]));
  }
  for (size_t c = 0; c < curve_surfaces.size(); ++c)
    for (int s : curve_surfaces[c]) layout.fe.push_back({s, int(c)});
  // Vertices: B-Rep vertices where two or more kept curves meet.
  std::vector<std::set<int>> corner_curves(brep.corners.size());
  for (size_t c = 0; c < brep.curves.size(); ++c)
    if (curve_of_edge[c] >= 0)
      for (int v : brep.curve_corners[c]) corner_curves[v].insert(curve_of_edge[c]);
  for (size_t v = 0; v < brep.corners.size(); ++v) {
    if (corner_curves[v].size() < 2) continue;
    const int id = int(layout.vertices.size());
    layout.vertices.push_back(user(brep.corners[v].position));
    for (int c : corner_curves[v]) layout.ev.push_back({c, id});
  }
  std::sort(layout.fe.begin(), layout.fe.end());
  std::sort(layout.ev.begin(), layout.ev.end());
  return layout;
}

}  // namespace nvd::fit
