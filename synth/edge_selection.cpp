#include "synth/edge_selection.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Circ.hxx>
#include <gp_Lin.hxx>

namespace nvd::synth {
namespace {
constexpr double kAngularTolerance = 1e-6;
constexpr double kDistanceTolerance = 1e-5;
}  // namespace

std::vector<TopoDS_Edge> selectEdges(const TopoDS_Shape& shape,
                                     const std::function<bool(const EdgeInfo&)>& keep) {
  TopTools_IndexedDataMapOfShapeListOfShape facesOfEdge;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, facesOfEdge);
  std::vector<TopoDS_Edge> chosen;
  for (int i = 1; i <= facesOfEdge.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(facesOfEdge.FindKey(i));
    const TopTools_ListOfShape& faces = facesOfEdge.FindFromIndex(i);
    if (BRep_Tool::Degenerated(edge) || faces.Extent() != 2) continue;
    EdgeInfo info;
    info.edge = edge;
    BRepAdaptor_Curve curve(edge);
    info.midpoint = curve.Value(0.5 * (curve.FirstParameter() + curve.LastParameter()));
    if (curve.GetType() == GeomAbs_Line) {
      info.isLine = true;
      info.lineDirection = curve.Line().Direction();
    } else if (curve.GetType() == GeomAbs_Circle) {
      info.isCircle = true;
      info.circleAxis = curve.Circle().Axis();
      info.circleRadius = curve.Circle().Radius();
    }
    info.faceA = faceKindOf(faces.First());
    info.faceB = faceKindOf(faces.Last());
    if (keep(info)) chosen.push_back(edge);
  }
  return chosen;
}

std::vector<TopoDS_Edge> straightEdgesAlong(const TopoDS_Shape& shape, const gp_Dir& direction,
                                            const std::function<bool(const gp_Pnt&)>& where) {
  return selectEdges(shape, [&](const EdgeInfo& e) {
    return e.isLine && e.lineDirection.IsParallel(direction, kAngularTolerance) &&
           e.between(FaceKind::Plane, FaceKind::Plane) && (!where || where(e.midpoint));
  });
}

std::vector<TopoDS_Edge> circularEdgesAround(const TopoDS_Shape& shape, const gp_Ax1& axis,
                                             const std::function<bool(const gp_Pnt&)>& where) {
  return selectEdges(shape, [&](const EdgeInfo& e) {
    if (!e.isCircle || !e.circleAxis.IsCoaxial(axis, kAngularTolerance, kDistanceTolerance))
      return false;
    const bool planeAndRound =
        e.between(FaceKind::Plane, FaceKind::Cylinder) || e.between(FaceKind::Plane, FaceKind::Cone);
    return planeAndRound && (!where || where(e.midpoint));
  });
}

std::vector<TopoDS_Edge> outerBoundaryOfPlanarFace(const TopoDS_Shape& shape, const gp_Dir& normal,
                                                   const gp_Pnt& pointOnFace) {
  std::vector<TopoDS_Edge> edges;
  for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next()) {
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    BRepAdaptor_Surface surface(face, Standard_False);
    if (surface.GetType() != GeomAbs_Plane) continue;
    gp_Dir outward = surface.Plane().Axis().Direction();
    if (face.Orientation() == TopAbs_REVERSED) outward.Reverse();
    if (!outward.IsEqual(normal, kAngularTolerance)) continue;
    if (surface.Plane().Distance(pointOnFace) > kDistanceTolerance) continue;
    BRepClass_FaceClassifier classifier(face, pointOnFace, 1e-6);
    if (classifier.State() != TopAbs_IN) continue;
    for (TopExp_Explorer e(BRepTools::OuterWire(face), TopAbs_EDGE); e.More(); e.Next())
      edges.push_back(TopoDS::Edge(e.Current()));
    break;
  }
  return edges;
}

}  // namespace nvd::synth
