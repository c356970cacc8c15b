#include "cad/nearest_primitive_exact.h"

#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <algorithm>
#include <limits>
#include <set>

namespace nvd::cad {
namespace {

double distanceTo(const TopoDS_Shape& point, const TopoDS_Shape& target) {
  BRepExtrema_DistShapeShape extrema(point, target);
  if (!extrema.IsDone() || extrema.NbSolution() == 0) return std::numeric_limits<double>::infinity();
  return extrema.Value();
}

double distanceToFaces(const TopoDS_Shape& point, const GtSurface& surface) {
  double d = std::numeric_limits<double>::infinity();
  for (const GtFace& f : surface.faces) d = std::min(d, distanceTo(point, f.face));
  return d;
}

double distanceToEdges(const TopoDS_Shape& point, const GtCurve& curve) {
  double d = std::numeric_limits<double>::infinity();
  for (const GtEdge& e : curve.edges) d = std::min(d, distanceTo(point, e.edge));
  return d;
}

}  // namespace

ExactNearest nearestPrimitiveExact(const GroundTruth& gt, const Vec3d& p, double tolerance) {
  const TopoDS_Shape point = BRepBuilderAPI_MakeVertex(gp_Pnt(p.x(), p.y(), p.z())).Shape();
  std::vector<double> face_distance(gt.surfaces.size());
  ExactNearest best;
  best.distance = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < gt.surfaces.size(); ++s) {
    face_distance[s] = distanceToFaces(point, gt.surfaces[s]);
    if (face_distance[s] < best.distance) best = {gt.surfaceId(int(s)), face_distance[s]};
  }
  std::set<int> curves;
  for (size_t s = 0; s < gt.surfaces.size(); ++s)
    if (face_distance[s] <= best.distance + tolerance) curves.insert(gt.surface_curves[s].begin(), gt.surface_curves[s].end());
  std::set<int> corners;
  int best_curve = -1;
  double best_curve_distance = std::numeric_limits<double>::infinity();
  for (int c : curves) {
    const double d = distanceToEdges(point, gt.curves[c]);
    if (d <= best.distance + tolerance) {
      corners.insert(gt.curve_corners[c].begin(), gt.curve_corners[c].end());
      if (d < best_curve_distance) {
        best_curve_distance = d;
        best_curve = c;
      }
    }
  }
  for (int v : corners) {
    const double d = (gt.corners[v].position - p).norm();
    if (d <= best.distance + tolerance) return {gt.cornerId(v), best.distance};
  }
  if (best_curve >= 0) return {gt.curveId(best_curve), best.distance};
  return best;
}

}  // namespace nvd::cad
