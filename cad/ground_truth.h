#pragma once
// Typed ground truth of a B-Rep in the canonical frame: one surface per B-Rep face, one
// curve per edge that separates faces or bounds an open face (seams inside one face and
// degenerate edges are not curves), corners = vertices shared by >= 2 curves, and the
// face-curve (FE) and curve-corner (EV) incidences. Primitive ids follow the authors'
// convention: curves [0,Nc), surfaces [Nc,Nc+Ns), corners [Nc+Ns, Nc+Ns+Nv).
//
// Unlike the authors' mesh-based GT (reference notes §3), arcs of one circle that the
// B-Rep keeps as separate edges are NOT merged into one curve; their shared vertex then
// counts as a corner.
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
  double area = 0.0;
  TopoDS_Face face;
};

struct GtCurve {
  CurveType type = CurveType::Other;
  std::string kind;
  Vec3d location = Vec3d::Zero();   // line: a point; circle/ellipse: centre
  Vec3d direction = Vec3d::UnitX(); // line: direction; circle/ellipse: plane normal (axis)
  Vec3d x_direction = Vec3d::UnitX();  // circle/ellipse: parameter-0 direction (ellipse: major axis)
  double radius = 0.0;              // circle; ellipse: major radius
  double minor_radius = 0.0;        // ellipse
  double first = 0.0, last = 0.0;   // trim range in the curve's own parameter
  Vec3d start = Vec3d::Zero(), end = Vec3d::Zero();
  double length = 0.0;
  bool closed = false;
  // Tangent-continuous (G1 or better) between its two faces, e.g. a fillet boundary: still
  // a curve of the B-Rep, but its exact Voronoi cell is empty (no point has its foot there).
  bool smooth = false;
  std::vector<int> surfaces;  // adjacent surface indices (1 for a free boundary, 2 usually)
  TopoDS_Edge edge;
};

struct GtCorner {
  Vec3d position = Vec3d::Zero();
  TopoDS_Vertex vertex;
};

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

  int curveId(int c) const { return c; }
  int surfaceId(int s) const { return int(curves.size()) + s; }
  int cornerId(int v) const { return int(curves.size() + surfaces.size()) + v; }
  int primitiveCount() const { return int(curves.size() + surfaces.size() + corners.size()); }
  size_t feCount() const;
  size_t evCount() const;
};

// Linear deflection (canonical units) of the triangulation extractGroundTruth stores in the
// canonical shape: it drives surface sampling weights and the Voronoi-label mesh, and is
// 1/16 of the grid spacing at R=256.
constexpr double kTriangulationDeflection = 5e-4;
constexpr double kTriangulationAngle = 0.1;  // radians

// `shape` is in user coordinates; the result holds a canonical, triangulated copy of it.
// `frame` (optional) replaces the shape's own bounding-box frame: a shape already in the
// canonical frame (a reconstruction's solid) passes the identity and is only copied.
GroundTruth extractGroundTruth(const TopoDS_Shape& shape, const CanonicalFrame* frame = nullptr);

}  // namespace nvd::cad
