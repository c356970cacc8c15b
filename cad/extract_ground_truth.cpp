#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <map>
#include <set>

#include "cad/canonical_shape.h"
#include "cad/ground_truth.h"
#include "cad/merge_same_surfaces.h"
#include "cad/triangulate_shape.h"
#include "core/error.h"

namespace nvd::cad {
namespace {

Vec3d toVec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3d toVec(const gp_Dir& d) { return {d.X(), d.Y(), d.Z()}; }

const char* surfaceKind(GeomAbs_SurfaceType t) {
  switch (t) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "bezier";
    case GeomAbs_BSplineSurface: return "bspline";
    case GeomAbs_SurfaceOfRevolution: return "revolution";
    case GeomAbs_SurfaceOfExtrusion: return "extrusion";
    case GeomAbs_OffsetSurface: return "offset";
    default: return "other";
  }
}

const char* curveKind(GeomAbs_CurveType t) {
  switch (t) {
    case GeomAbs_Line: return "line";
    case GeomAbs_Circle: return "circle";
    case GeomAbs_Ellipse: return "ellipse";
    case GeomAbs_Hyperbola: return "hyperbola";
    case GeomAbs_Parabola: return "parabola";
    case GeomAbs_BezierCurve: return "bezier";
    case GeomAbs_BSplineCurve: return "bspline";
    case GeomAbs_OffsetCurve: return "offset";
    default: return "other";
  }
}

GtSurface describeFace(const TopoDS_Face& face, int index) {
  GtSurface s;
  BRepAdaptor_Surface surface(face);
  const GeomAbs_SurfaceType t = surface.GetType();
  s.kind = surfaceKind(t);
  switch (t) {
    case GeomAbs_Plane: {
      const gp_Pln p = surface.Plane();
      s.type = SurfaceType::Plane;
      s.location = toVec(p.Location());
      s.axis = toVec(p.Axis().Direction());
      s.x_direction = toVec(p.XAxis().Direction());
      break;
    }
    case GeomAbs_Cylinder: {
      const gp_Cylinder c = surface.Cylinder();
      s.type = SurfaceType::Cylinder;
      s.location = toVec(c.Location());
      s.axis = toVec(c.Axis().Direction());
      s.x_direction = toVec(c.XAxis().Direction());
      s.radius = c.Radius();
      break;
    }
    case GeomAbs_Cone: {
      const gp_Cone c = surface.Cone();
      s.type = SurfaceType::Cone;
      s.location = toVec(c.Location());
      s.axis = toVec(c.Axis().Direction());
      s.x_direction = toVec(c.XAxis().Direction());
      s.radius = c.RefRadius();
      s.semi_angle = c.SemiAngle();
      s.apex = toVec(c.Apex());
      break;
    }
    case GeomAbs_Sphere: {
      const gp_Sphere c = surface.Sphere();
      s.type = SurfaceType::Sphere;
      s.location = toVec(c.Location());
      s.axis = toVec(c.Position().Direction());
      s.x_direction = toVec(c.XAxis().Direction());
      s.radius = c.Radius();
      break;
    }
    case GeomAbs_Torus: {
      const gp_Torus c = surface.Torus();
      s.type = SurfaceType::Torus;
      s.location = toVec(c.Location());
      s.axis = toVec(c.Axis().Direction());
      s.x_direction = toVec(c.XAxis().Direction());
      s.radius = c.MajorRadius();
      s.minor_radius = c.MinorRadius();
      break;
    }
    default:
      s.type = SurfaceType::Other;
  }
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  s.area = props.Mass();
  s.faces.push_back({face, s.area, index});
  return s;
}

GtCurve describeEdge(const TopoDS_Edge& edge) {
  GtCurve c;
  BRepAdaptor_Curve curve(edge);
  const GeomAbs_CurveType t = curve.GetType();
  c.kind = curveKind(t);
  c.first = curve.FirstParameter();
  c.last = curve.LastParameter();
  switch (t) {
    case GeomAbs_Line: {
      const gp_Lin l = curve.Line();
      c.type = CurveType::Line;
      c.location = toVec(l.Location());
      c.direction = toVec(l.Direction());
      break;
    }
    case GeomAbs_Circle: {
      const gp_Circ k = curve.Circle();
      c.type = CurveType::Circle;
      c.location = toVec(k.Location());
      c.direction = toVec(k.Axis().Direction());
      c.x_direction = toVec(k.XAxis().Direction());
      c.radius = k.Radius();
      break;
    }
    case GeomAbs_Ellipse: {
      const gp_Elips e = curve.Ellipse();
      c.type = CurveType::Ellipse;
      c.location = toVec(e.Location());
      c.direction = toVec(e.Axis().Direction());
      c.x_direction = toVec(e.XAxis().Direction());
      c.radius = e.MajorRadius();
      c.minor_radius = e.MinorRadius();
      break;
    }
    default:
      c.type = CurveType::Other;
  }
  c.start = toVec(curve.Value(c.first));
  c.end = toVec(curve.Value(c.last));
  c.length = GCPnts_AbscissaPoint::Length(curve, c.first, c.last);
  c.closed = BRep_Tool::IsClosed(edge) || (c.start - c.end).norm() <= BRep_Tool::Tolerance(edge);
  c.edges.push_back({edge, c.length});
  return c;
}

// A seam is an edge used twice by one face (e.g. the generator line of a closed cylinder);
// it is a parametrisation artefact, not a crease of the part.
bool isSeamEdge(const TopoDS_Edge& edge, const TopTools_ListOfShape& faces) {
  if (faces.Extent() != 1) return false;
  return BRep_Tool::IsClosed(edge, TopoDS::Face(faces.First()));
}

GroundTruth extract(const TopoDS_Shape& user_shape, const CanonicalFrame* given_frame) {
  GroundTruth gt;
  gt.frame = given_frame ? *given_frame : canonicalFrameOfShape(user_shape);
  gt.shape = given_frame && given_frame->scale == 1.0 && given_frame->center.isZero()
                 ? BRepBuilderAPI_Copy(user_shape).Shape()
                 : transformShapeToCanonical(user_shape, gt.frame);

  // Stores each edge's continuity between its faces (angular tolerance ~0.5 degree), read
  // back below to flag tangent edges.
  BRepLib::EncodeRegularity(gt.shape, 1e-2);
  TopTools_IndexedMapOfShape face_map, edge_map, vertex_map;
  TopExp::MapShapes(gt.shape, TopAbs_FACE, face_map);
  TopExp::MapShapes(gt.shape, TopAbs_EDGE, edge_map);
  TopExp::MapShapes(gt.shape, TopAbs_VERTEX, vertex_map);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces, vertex_edges;
  TopExp::MapShapesAndUniqueAncestors(gt.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  TopExp::MapShapesAndUniqueAncestors(gt.shape, TopAbs_VERTEX, TopAbs_EDGE, vertex_edges);

  for (int i = 1; i <= face_map.Extent(); ++i) gt.surfaces.push_back(describeFace(TopoDS::Face(face_map(i)), i - 1));

  std::vector<int> curve_of_edge(edge_map.Extent() + 1, -1);
  gt.surface_curves.resize(gt.surfaces.size());
  for (int i = 1; i <= edge_map.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(edge_map(i));
    if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge)) {
      ++gt.degenerate_edges;
      continue;
    }
    const int fi = edge_faces.FindIndex(edge);
    static const TopTools_ListOfShape kNoFaces;
    const TopTools_ListOfShape& faces = fi > 0 ? edge_faces(fi) : kNoFaces;
    if (isSeamEdge(edge, faces)) {
      ++gt.seam_edges;
      continue;
    }
    const int curve = int(gt.curves.size());
    gt.curves.push_back(describeEdge(edge));
    curve_of_edge[i] = curve;
    for (const TopoDS_Shape& f : faces) {
      gt.surface_curves[face_map.FindIndex(f) - 1].push_back(curve);
      gt.curves.back().surfaces.push_back(face_map.FindIndex(f) - 1);
    }
    if (faces.Extent() == 2)
      gt.curves.back().smooth =
          BRep_Tool::Continuity(edge, TopoDS::Face(faces.First()), TopoDS::Face(faces.Last())) >= GeomAbs_G1;
  }

  gt.curve_corners.resize(gt.curves.size());
  for (int i = 1; i <= vertex_edges.Extent(); ++i) {
    std::set<int> curves;
    for (const TopoDS_Shape& e : vertex_edges(i)) {
      const int c = curve_of_edge[edge_map.FindIndex(e)];
      if (c >= 0) curves.insert(c);
    }
    if (curves.size() < 2) continue;
    const TopoDS_Vertex& vertex = TopoDS::Vertex(vertex_edges.FindKey(i));
    const int corner = int(gt.corners.size());
    gt.corners.push_back({toVec(BRep_Tool::Pnt(vertex)), vertex});
    for (int c : curves) gt.curve_corners[c].push_back(corner);
  }
  for (auto& list : gt.surface_curves) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  if (gt.surfaces.empty() && gt.curves.empty()) throw Error("shape has no faces and no curves");
  triangulateShape(gt.shape, kTriangulationDeflection, kTriangulationAngle);
  return gt;
}

}  // namespace

size_t GroundTruth::feCount() const {
  size_t n = 0;
  for (const auto& l : surface_curves) n += l.size();
  return n;
}

size_t GroundTruth::evCount() const {
  size_t n = 0;
  for (const auto& l : curve_corners) n += l.size();
  return n;
}

size_t GroundTruth::faceCount() const {
  size_t n = 0;
  for (const auto& s : surfaces) n += s.faces.size();
  return n;
}

size_t GroundTruth::edgeCount() const {
  size_t n = 0;
  for (const auto& c : curves) n += c.edges.size();
  return n;
}

std::vector<SurfaceFace> facesOfSurfaces(const GroundTruth& gt) {
  std::vector<SurfaceFace> faces;
  for (size_t s = 0; s < gt.surfaces.size(); ++s)
    for (const GtFace& face : gt.surfaces[s].faces) faces.push_back({int(s), &face});
  std::stable_sort(faces.begin(), faces.end(),
                   [](const SurfaceFace& a, const SurfaceFace& b) { return a.face->index < b.face->index; });
  return faces;
}

GroundTruth extractGroundTruth(const TopoDS_Shape& shape, const CanonicalFrame* frame, GtPrimitives primitives) {
  if (shape.IsNull()) throw Error("extractGroundTruth: the shape is null");
  try {
    GroundTruth per_face = extract(shape, frame);
    return primitives == GtPrimitives::PerPrimitive ? mergeSameSurfaces(per_face) : per_face;
  } catch (const Standard_Failure& failure) {
    throw Error(std::string("ground-truth extraction failed in OpenCASCADE: ") + failure.GetMessageString());
  }
}

}  // namespace nvd::cad
