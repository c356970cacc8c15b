#pragma once
// Typed ground truth of a B-Rep in the canonical frame, the face-curve (FE) and
// curve-corner (EV) incidences, and primitive ids in the authors' convention: curves
// [0,Nc), surfaces [Nc,Nc+Ns), corners [Nc+Ns, Nc+Ns+Nv).
//
// Two granularities (GtPrimitives):
// - PerFace, the file's own topology: one surface per B-Rep face, one curve per edge that
//   separates faces or bounds an open face (seams inside one face and degenerate edges are
//   not curves), corners = vertices shared by >= 2 curves. Arcs of one circle kept as
//   separate edges stay separate curves and their shared vertex is a corner.
// - PerPrimitive (`nvd gt`'s default): mergeSameSurfaces (merge_same_surfaces.h) over the
//   per-face result: the faces on one geometric surface are one surface, edges between two
//   of them are dropped like seams, edges on one curve between the same surfaces are one
//   curve, and corners are the vertices of >= 2 of those merged curves (as the authors
//   merge the arcs of one circle, reference notes §3).
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Vertex.hxx>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/geometry.h"
#include "core/primitive_types.h"

namespace nvd::cad {

using nvd::CurveType;
using nvd::SurfaceType;

// One B-Rep face of a surface. `index` is its position in the file's face order
// (TopExp::MapShapes), which seeds its samples, so merging faces only relabels them.
struct GtFace {
  TopoDS_Face face;
  double area = 0.0;
  int index = 0;
};

// One B-Rep edge of a curve.
struct GtEdge {
  TopoDS_Edge edge;
  double length = 0.0;
};

// Parameters are those of OpenCASCADE's gp_ elementary types, in canonical coordinates.
struct GtSurface {
  SurfaceType type = SurfaceType::Other;
  std::string kind;             // OpenCASCADE type, e.g. "bspline" for Other
  Vec3d location = Vec3d::Zero();  // plane: a point; cyl/cone: axis origin (cone: where r=radius); sphere/torus: centre
  Vec3d axis = Vec3d::UnitZ();     // plane: normal; cyl/cone/torus: axis; sphere: polar axis
  Vec3d x_direction = Vec3d::UnitX();
  double radius = 0.0;          // cyl, sphere, cone (reference radius), torus (major)
  double minor_radius = 0.0;    // torus
  double semi_angle = 0.0;      // cone, radians
  Vec3d apex = Vec3d::Zero();   // cone
  double area = 0.0;             // of all its faces
  std::vector<GtFace> faces;    // one per B-Rep face; several where faces on one surface are merged
};

struct GtCurve {
  CurveType type = CurveType::Other;
  std::string kind;
  Vec3d location = Vec3d::Zero();   // line: a point; circle/ellipse: centre
  Vec3d direction = Vec3d::UnitX(); // line: direction; circle/ellipse: plane normal (axis)
  Vec3d x_direction = Vec3d::UnitX();  // circle/ellipse: parameter-0 direction (ellipse: major axis)
  double radius = 0.0;              // circle; ellipse: major radius
  double minor_radius = 0.0;        // ellipse
  double first = 0.0, last = 0.0;   // trim range in the curve's own parameter (its first edge's)
  Vec3d start = Vec3d::Zero(), end = Vec3d::Zero();  // merged and open: the chain's two free ends (in pieces: its first edge's)
  double length = 0.0;              // of all its edges
  bool closed = false;
  // Tangent-continuous (G1 or better) between its two faces, e.g. a fillet boundary: still
  // a curve of the B-Rep, but its exact Voronoi cell is empty (no point has its foot there).
  bool smooth = false;
  std::vector<int> surfaces;  // adjacent surface indices (1 for a free boundary, 2 usually)
  std::vector<GtEdge> edges;  // one per B-Rep edge; several where edges on one curve are merged
};

struct GtCorner {
  Vec3d position = Vec3d::Zero();
  TopoDS_Vertex vertex;
};

// PerFace: the file's faces and edges as they are; PerPrimitive: faces on one surface and
// edges on one curve merged (see the top of this file).
enum class GtPrimitives { PerFace, PerPrimitive };

struct GroundTruth {
  CanonicalFrame frame;          // user -> canonical
  TopoDS_Shape shape;            // the B-Rep in canonical coordinates
  std::vector<GtSurface> surfaces;
  std::vector<GtCurve> curves;
  std::vector<GtCorner> corners;
  std::vector<std::vector<int>> surface_curves;  // FE: per surface, its curve indices (sorted)
  std::vector<std::vector<int>> curve_corners;   // EV: per curve, its corner indices (sorted)
  int seam_edges = 0;            // skipped: closed edge inside a single face
  int degenerate_edges = 0;      // skipped: collapsed edge (e.g. sphere pole)
  GtPrimitives primitives = GtPrimitives::PerFace;
  int inner_edges = 0;           // PerPrimitive, dropped: edge between two faces of one merged surface

  int curveId(int c) const { return c; }
  int surfaceId(int s) const { return int(curves.size()) + s; }
  int cornerId(int v) const { return int(curves.size() + surfaces.size()) + v; }
  int primitiveCount() const { return int(curves.size() + surfaces.size() + corners.size()); }
  size_t feCount() const;
  size_t evCount() const;
  size_t faceCount() const;      // B-Rep faces behind the surfaces
  size_t edgeCount() const;      // B-Rep edges behind the curves (inner, seam, degenerate ones not counted)
};

// Every B-Rep face of the ground truth with the index of its surface, in the file's face
// order (GtFace::index): samples drawn in this order, merged or not, differ only in their tags.
struct SurfaceFace {
  int surface = 0;
  const GtFace* face = nullptr;
};
std::vector<SurfaceFace> facesOfSurfaces(const GroundTruth& gt);

// Linear deflection (canonical units) of the triangulation extractGroundTruth stores in the
// canonical shape: it drives surface sampling weights and the Voronoi-label mesh, and is
// 1/16 of the grid spacing at R=256.
constexpr double kTriangulationDeflection = 5e-4;
constexpr double kTriangulationAngle = 0.1;  // radians

// `shape` is in user coordinates; the result holds a canonical, triangulated copy of it.
// `frame` (optional) replaces the shape's own bounding-box frame: a shape already in the
// canonical frame (a reconstruction's solid) passes the identity and is only copied.
// PerFace is the default of the library's callers (a reconstruction's layout maps faces to
// its own fitted surfaces, training labels); `nvd gt` asks for PerPrimitive.
GroundTruth extractGroundTruth(const TopoDS_Shape& shape, const CanonicalFrame* frame = nullptr,
                               GtPrimitives primitives = GtPrimitives::PerFace);

}  // namespace nvd::cad
