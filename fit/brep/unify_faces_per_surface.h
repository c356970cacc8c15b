#pragma once
// The faces of each surface merged on their own: per shell of each solid, the faces that share one
// Geom_Surface (the arrangement splits a fitted surface into many faces, all on its surface)
// go through ShapeUpgrade_UnifySameDomain as a shell of just those faces, faces only (the
// edges they share with other surfaces stay as they are, so the shell stays connected). A
// group's result is kept only when its area equals the group's (relative 1e-4: merging faces
// of one surface changes no area; a wire rebuilt wrongly does, +2 % was seen); otherwise, or
// when OCC raises, the group keeps its faces.
//
// Why: UnifySameDomain over the whole solid stalls on one awkward group and then merges
// nothing (the shipped flange: 224 faces, more than 10 s, then given up; its 26 surfaces
// merge one by one in 0.05 s, except one cylinder of 24 faces that stalls alone). So the
// groups run in a child process (fit/brep/shape_job_in_child.h) that reports each finished group;
// a group that takes longer than `group_seconds` is left out and the child restarted
// without it, until every group is done or `total_seconds` have passed.
#include <optional>
#include <string>

#include <TopoDS_Shape.hxx>

namespace nvd::fit {

struct SurfaceUnifyResult {
  TopoDS_Shape shape;
  int groups = 0;     // surfaces with two or more faces in one shell
  int merged = 0;     // of those, merged (fewer faces, same area)
  int left_out = 0;   // stalled past group_seconds (or crashed), left as they were
  int refused = 0;    // OCC raised, or the area changed
  int faces_before = 0, faces_after = 0;
};

// nullopt with `why` when no result came back (the child failed outside any group, or time ran out).
std::optional<SurfaceUnifyResult> unifyFacesPerSurface(const TopoDS_Shape& solid, double group_seconds,
                                                       double total_seconds, std::string& why);

}  // namespace nvd::fit
