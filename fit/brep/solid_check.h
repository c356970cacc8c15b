#pragma once
// The checks a solid must pass before it is handed out as one (fit/brep/build_solid.h), for any
// shape (e.g. one read back from STEP).
#include <TopoDS_Shape.hxx>
#include <string>

namespace nvd::fit {

// A repaired or merged solid replaces the one it came from only when its volume is within this
// share of the original's: far below the surfaces' own accuracy (a tenth of a voxel over the
// part's area is about 1 %), far above nothing; a repair or unify gone wrong changes far more
// (0.011 % and 0.012 % were measured on valid unified results refused at 1e-4).
constexpr double kMaxRepairVolumeChange = 1e-3;
// ShapeFix may raise tolerances up to this (voxels) while repairing a solid.
constexpr double kMaxFixToleranceVoxels = 0.05;
// ShapeFix runs in a child process (fit/brep/shape_job_in_child.h) stopped after this long.
constexpr double kMaxRepairSeconds = 10;

struct SolidCheck {
  bool valid = false, closed = false, manifold = false;
  int solids = 0, faces = 0, edges = 0, vertices = 0;
  double volume = 0;
  std::string problem;  // empty when valid
};
// Solids, BRepCheck_Analyzer valid, no free or non-manifold edges, positive volume (an empty
// compound is "valid" to BRepCheck).
SolidCheck checkSolid(const TopoDS_Shape& shape);

// checkSolid, and when the solids fail it only in BRepCheck (a self-intersecting wire
// from edges the booleans left a tolerance apart), ShapeFix, then a STEP round trip
// (fit/brep/step_round_trip.h): the first result that checks valid with the same volume replaces
// `shape`, and `repaired` names the repair.
// h: the grid spacing, which bounds ShapeFix's tolerance.
SolidCheck checkRepaired(TopoDS_Shape& shape, double h, std::string* repaired = nullptr);

}  // namespace nvd::fit
