#include "cad/feature_mesh.h"

#include <BRep_Tool.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

namespace nvd::cad {

FeatureMesh buildFeatureMesh(const GroundTruth& gt) {
  FeatureMesh mesh;
  TopTools_IndexedMapOfShape curve_edges, corner_vertices;
  std::vector<int> curve_of_edge;  // curve_edges' order: a merged curve holds several edges
  for (size_t c = 0; c < gt.curves.size(); ++c)
    for (const GtEdge& e : gt.curves[c].edges)
      if (curve_edges.Add(e.edge) > int(curve_of_edge.size())) curve_of_edge.push_back(int(c));
  for (const auto& v : gt.corners) corner_vertices.Add(v.vertex);

  for (const SurfaceFace& surface_face : facesOfSurfaces(gt)) {
    const TopoDS_Face& face = surface_face.face->face;
    const int s = surface_face.surface;
    TopLoc_Location loc;
    const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) {
      ++mesh.untriangulated_faces;
      continue;
    }
    const gp_Trsf trsf = loc.Transformation();
    const int base = int(mesh.vertices.size());
    for (int n = 1; n <= tri->NbNodes(); ++n) {
      const gp_Pnt p = tri->Node(n).Transformed(trsf);
      mesh.vertices.push_back({p.X(), p.Y(), p.Z()});
      mesh.vertex_feature.push_back(-1);
    }
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      mesh.triangles.push_back({base + a - 1, base + b - 1, base + c - 1});
      mesh.triangle_surface.push_back(s);
    }
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
      const int edge_index = curve_edges.FindIndex(edge) - 1;
      if (edge_index < 0) continue;  // seam, degenerate, or inside one merged surface: surface nodes
      const int curve = curve_of_edge[edge_index];
      // The location argument is the triangulation's (the face's), not the edge's own.
      const Handle(Poly_PolygonOnTriangulation) poly = BRep_Tool::PolygonOnTriangulation(edge, tri, loc);
      if (poly.IsNull()) continue;
      const TColStd_Array1OfInteger& nodes = poly->Nodes();
      const int id = gt.curveId(curve);
      for (int i = nodes.Lower(); i <= nodes.Upper(); ++i) {
        int& feature = mesh.vertex_feature[base + nodes(i) - 1];
        if (feature < gt.cornerId(0)) feature = id;  // never demote a corner set by another edge
        if (i < nodes.Upper()) mesh.edge_curve[FeatureMesh::edgeKey(base + nodes(i) - 1, base + nodes(i + 1) - 1)] = id;
      }
      // The polygon's end nodes are the edge's vertices; a corner vertex overrides the curve.
      TopoDS_Vertex v_first, v_last;
      TopExp::Vertices(edge, v_first, v_last);
      for (const TopoDS_Vertex& v : {v_first, v_last}) {
        if (v.IsNull()) continue;
        const int corner = corner_vertices.FindIndex(v) - 1;
        if (corner < 0) continue;
        const gp_Pnt vp = BRep_Tool::Pnt(v);
        const Vec3d pos(vp.X(), vp.Y(), vp.Z());
        const int n_first = base + nodes(nodes.Lower()) - 1, n_last = base + nodes(nodes.Upper()) - 1;
        const int node = (mesh.vertices[n_first] - pos).norm() <= (mesh.vertices[n_last] - pos).norm() ? n_first : n_last;
        mesh.vertex_feature[node] = gt.cornerId(corner);
      }
    }
  }
  return mesh;
}

}  // namespace nvd::cad
