#include "fit/brep/solid_check.h"

#include <BRepCheck_Analyzer.hxx>
#include <BRep_Tool.hxx>
#include <Precision.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <cmath>
#include <functional>
#include <optional>
#include <unordered_map>

#include "core/number_text.h"
#include "fit/brep/shape_job_in_child.h"
#include "fit/brep/shape_measures.h"
#include "fit/brep/step_round_trip.h"

namespace nvd::fit {

SolidCheck checkSolid(const TopoDS_Shape& shape) {
  SolidCheck c;
  if (shape.IsNull()) {
    c.problem = "no shape";
    return c;
  }
  TopTools_IndexedMapOfShape faces, edges, vertices;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  c.faces = faces.Extent();
  c.edges = edges.Extent();
  c.vertices = vertices.Extent();
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) ++c.solids;
  // Uses of each edge by the faces' boundaries. INTERNAL and EXTERNAL edges (curves the
  // booleans left inside a face without splitting it) bound nothing, so they are not counted;
  // a seam counts twice, once per orientation.
  std::unordered_map<const void*, int> edge_uses;
  for (TopExp_Explorer fx(shape, TopAbs_FACE); fx.More(); fx.Next())
    for (TopExp_Explorer ex(fx.Current(), TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopAbs_Orientation o = ex.Current().Orientation();
      if (o != TopAbs_FORWARD && o != TopAbs_REVERSED) continue;
      if (BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) continue;
      ++edge_uses[ex.Current().TShape().get()];
    }
  int free_edges = 0, nonmanifold = 0;
  for (const auto& [edge, n] : edge_uses) {
    if (n == 1) ++free_edges;
    if (n > 2) ++nonmanifold;
  }
  c.closed = c.faces > 0 && free_edges == 0;
  c.manifold = nonmanifold == 0;
  bool brep_valid = false;
  try {
    brep_valid = BRepCheck_Analyzer(shape).IsValid();
    if (c.solids > 0) c.volume = volumeOf(shape);
  } catch (const Standard_Failure&) {
    brep_valid = false;
  }
  if (c.solids == 0) c.problem = "no solid";
  else if (!brep_valid) c.problem = "BRepCheck_Analyzer reports an invalid shape";
  else if (!c.closed) c.problem = std::to_string(free_edges) + " free edges";
  else if (!c.manifold) c.problem = std::to_string(nonmanifold) + " non-manifold edges";
  else if (!(c.volume > 0)) c.problem = "volume " + numberText(c.volume) + " is not positive";
  c.valid = c.problem.empty();
  return c;
}

SolidCheck checkRepaired(TopoDS_Shape& shape, double h, std::string* repaired) {
  SolidCheck check = checkSolid(shape);
  if (check.valid || check.solids < 1 || !(check.volume > 0)) return check;
  // In a child process: on some shells ShapeFix recurses without end and overflows the stack
  // (synthetic 110003 at 1 % noise), which no handler here could catch.
  const ShapeJobResult fix = runShapeJobInChild(
      [&](const std::function<void(char)>&) -> std::optional<TopoDS_Shape> {
        ShapeFix_Shape fixer(shape);
        fixer.SetPrecision(Precision::Confusion());
        fixer.SetMaxTolerance(kMaxFixToleranceVoxels * h);
        fixer.Perform();
        return fixer.Shape();
      },
      kMaxRepairSeconds, kMaxRepairSeconds);
  if (fix.shape) {
    const SolidCheck fixed = checkSolid(*fix.shape);
    if (fixed.valid && std::abs(fixed.volume - check.volume) <= kMaxRepairVolumeChange * check.volume) {
      shape = *fix.shape;
      if (repaired) *repaired = "ShapeFix";
      return fixed;
    }
  }
  // The same shape read back from STEP, with its pcurves and tolerances rebuilt.
  try {
    if (const std::optional<TopoDS_Shape> read = stepRoundTrip(shape)) {
      const SolidCheck back = checkSolid(*read);
      if (back.valid && std::abs(back.volume - check.volume) <= kMaxRepairVolumeChange * check.volume) {
        shape = *read;
        if (repaired) *repaired = "a STEP round trip";
        return back;
      }
    }
  } catch (const Standard_Failure&) {
  }
  return check;
}

}  // namespace nvd::fit
