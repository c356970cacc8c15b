#include "cad/merge_same_surfaces.h"

#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <map>
#include <set>

#include "cad/same_geometry.h"

namespace nvd::cad {
namespace {

// Each per-face surface's merged index. A face joins the first merged surface whose first
// face it matches: comparing with one fixed member keeps tolerances from chaining along a
// run of nearly equal faces.
std::vector<int> groupSameSurfaces(const std::vector<GtSurface>& surfaces, std::vector<GtSurface>& merged) {
  std::vector<int> group(surfaces.size(), -1);
  std::vector<int> first_member;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    for (size_t g = 0; g < merged.size() && group[s] < 0; ++g)
      if (onSameSurface(surfaces[first_member[g]], surfaces[s])) group[s] = int(g);
    if (group[s] < 0) {
      group[s] = int(merged.size());
      first_member.push_back(int(s));
      merged.push_back(surfaces[s]);
      continue;
    }
    GtSurface& into = merged[group[s]];
    into.faces.insert(into.faces.end(), surfaces[s].faces.begin(), surfaces[s].faces.end());
    into.area += surfaces[s].area;
  }
  return group;
}

// Closed when every vertex joins an even number of its edges' ends; open, its start and
// end are the two vertices used once (a curve in pieces, e.g. a line on both sides of a slot,
// keeps its first edge's). A single edge keeps what extraction measured.
void finishMergedCurve(GtCurve& curve) {
  if (curve.edges.size() < 2) return;
  TopTools_IndexedMapOfShape vertices;
  std::vector<int> uses;
  curve.length = 0.0;
  for (const GtEdge& e : curve.edges) {
    curve.length += e.length;
    TopoDS_Vertex ends[2];
    TopExp::Vertices(e.edge, ends[0], ends[1]);
    for (const TopoDS_Vertex& v : ends) {
      if (v.IsNull()) continue;
      const int i = vertices.Add(v);
      if (i > int(uses.size())) uses.push_back(0);
      ++uses[i - 1];
    }
  }
  std::vector<Vec3d> free_ends;
  for (int i = 1; i <= vertices.Extent(); ++i)
    if (uses[i - 1] % 2 == 1) {
      const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(vertices(i)));
      free_ends.push_back({p.X(), p.Y(), p.Z()});
    }
  curve.closed = free_ends.empty();
  if (curve.closed) {
    curve.end = curve.start;
  } else if (free_ends.size() == 2) {
    curve.start = free_ends[0];
    curve.end = free_ends[1];
  }
}

// Per-face curve -> merged curve index (-1: dropped inside one merged surface).
std::vector<int> mergeCurves(const GroundTruth& per_face, const std::vector<int>& surface_group, GroundTruth& out) {
  std::vector<int> merged_of(per_face.curves.size(), -1);
  std::map<std::vector<int>, std::vector<int>> curves_between;  // merged surfaces -> merged curves
  for (size_t c = 0; c < per_face.curves.size(); ++c) {
    const GtCurve& curve = per_face.curves[c];
    std::vector<int> groups;  // its merged surfaces, in the order its faces list them
    for (int s : curve.surfaces)
      if (std::find(groups.begin(), groups.end(), surface_group[s]) == groups.end()) groups.push_back(surface_group[s]);
    if (curve.surfaces.size() >= 2 && groups.size() == 1) {
      ++out.inner_edges;
      continue;
    }
    std::vector<int> key = groups;
    std::sort(key.begin(), key.end());
    std::vector<int>& candidates = curves_between[key];
    for (int k : candidates)
      if (onSameCurve(out.curves[k], curve)) merged_of[c] = k;
    if (merged_of[c] >= 0) {
      GtCurve& into = out.curves[merged_of[c]];
      into.edges.insert(into.edges.end(), curve.edges.begin(), curve.edges.end());
      into.smooth = into.smooth && curve.smooth;
      continue;
    }
    merged_of[c] = int(out.curves.size());
    candidates.push_back(merged_of[c]);
    out.curves.push_back(curve);
    out.curves.back().surfaces = groups;
  }
  for (GtCurve& curve : out.curves) finishMergedCurve(curve);
  return merged_of;
}

// Corners again: per-face corners where >= 2 distinct merged curves still meet.
void mergeCorners(const GroundTruth& per_face, const std::vector<int>& merged_of, GroundTruth& out) {
  std::vector<std::set<int>> curves_at(per_face.corners.size());
  for (size_t c = 0; c < per_face.curves.size(); ++c)
    if (merged_of[c] >= 0)
      for (int v : per_face.curve_corners[c]) curves_at[v].insert(merged_of[c]);
  out.curve_corners.assign(out.curves.size(), {});
  for (size_t v = 0; v < per_face.corners.size(); ++v) {
    if (curves_at[v].size() < 2) continue;
    const int corner = int(out.corners.size());
    out.corners.push_back(per_face.corners[v]);
    for (int k : curves_at[v]) out.curve_corners[k].push_back(corner);
  }
}

}  // namespace

GroundTruth mergeSameSurfaces(const GroundTruth& per_face) {
  GroundTruth out;
  out.frame = per_face.frame;
  out.shape = per_face.shape;
  out.seam_edges = per_face.seam_edges;
  out.degenerate_edges = per_face.degenerate_edges;
  out.inner_edges = per_face.inner_edges;
  out.primitives = GtPrimitives::PerPrimitive;
  const std::vector<int> surface_group = groupSameSurfaces(per_face.surfaces, out.surfaces);
  const std::vector<int> merged_of = mergeCurves(per_face, surface_group, out);
  out.surface_curves.assign(out.surfaces.size(), {});
  for (size_t k = 0; k < out.curves.size(); ++k)
    for (int s : out.curves[k].surfaces) out.surface_curves[s].push_back(int(k));
  for (auto& list : out.surface_curves) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  mergeCorners(per_face, merged_of, out);
  return out;
}

}  // namespace nvd::cad
