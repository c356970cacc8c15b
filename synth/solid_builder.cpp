#include "synth/solid_builder.h"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <memory>

#include "synth/part_check.h"

namespace nvd::synth {
namespace {

enum Operation { kFuse, kCut, kCommon };

// A boolean result is a compound; a part is its single solid.
TopoDS_Shape singleSolidOf(const TopoDS_Shape& shape) {
  TopoDS_Shape solid;
  int n = 0;
  for (TopExp_Explorer it(shape, TopAbs_SOLID); it.More(); it.Next()) {
    solid = it.Current();
    ++n;
  }
  return n == 1 ? solid : TopoDS_Shape();
}

// Booleans split faces along seams of the tools (a fused box leaves coplanar pieces);
// merging same-surface neighbours gives the face structure a CAD user would draw.
TopoDS_Shape mergeSameSurfaceFaces(const TopoDS_Shape& shape) {
  ShapeUpgrade_UnifySameDomain unify(shape, Standard_True, Standard_True, Standard_False);
  unify.Build();
  return unify.Shape();
}

bool allFacesAnalytic(const TopoDS_Shape& shape) {
  for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next())
    if (faceKindOf(it.Current()) == FaceKind::Other) return false;
  return true;
}

}  // namespace

SolidBuilder::SolidBuilder(const TopoDS_Shape& base) {
  if (!offer(base)) throw GenerationFailed("base body is not an acceptable solid");
  kept_ = 0;
}

bool SolidBuilder::offer(const TopoDS_Shape& candidate) {
  const TopoDS_Shape solid = candidate.IsNull() ? TopoDS_Shape() : singleSolidOf(candidate);
  const int faces = solid.IsNull() ? 0 : countFaces(solid);
  const bool ok = !solid.IsNull() && faces <= kMaxFaces && allFacesAnalytic(solid) &&
                  BRepCheck_Analyzer(solid).IsValid();
  if (!ok) {
    ++dropped_;
    return false;
  }
  shape_ = solid;
  faces_ = faces;
  ++kept_;
  return true;
}

bool SolidBuilder::boolean(int operation, const TopTools_ListOfShape& tools) {
  try {
    TopTools_ListOfShape objects;
    objects.Append(shape_);
    std::unique_ptr<BRepAlgoAPI_BooleanOperation> op;
    if (operation == kFuse) op = std::make_unique<BRepAlgoAPI_Fuse>();
    else if (operation == kCut) op = std::make_unique<BRepAlgoAPI_Cut>();
    else op = std::make_unique<BRepAlgoAPI_Common>();
    op->SetArguments(objects);
    op->SetTools(tools);
    // Leave the current solid untouched so a dropped feature really changes nothing.
    op->SetNonDestructive(Standard_True);
    op->SetRunParallel(Standard_False);
    op->Build();
    if (!op->IsDone() || op->HasErrors()) {
      ++dropped_;
      return false;
    }
    return offer(mergeSameSurfaceFaces(op->Shape()));
  } catch (const Standard_Failure&) {
    ++dropped_;
    return false;
  }
}

bool SolidBuilder::fuse(const TopoDS_Shape& tool) {
  TopTools_ListOfShape tools;
  tools.Append(tool);
  return boolean(kFuse, tools);
}

bool SolidBuilder::cut(const TopoDS_Shape& tool) {
  TopTools_ListOfShape tools;
  tools.Append(tool);
  return boolean(kCut, tools);
}

bool SolidBuilder::cut(const std::vector<TopoDS_Shape>& tools) {
  if (tools.empty()) return false;
  TopTools_ListOfShape list;
  for (const TopoDS_Shape& t : tools) list.Append(t);
  return boolean(kCut, list);
}

bool SolidBuilder::common(const TopoDS_Shape& tool) {
  TopTools_ListOfShape tools;
  tools.Append(tool);
  return boolean(kCommon, tools);
}

bool SolidBuilder::round(const std::vector<TopoDS_Edge>& edges, double radius) {
  if (edges.empty() || !(radius > 0)) return false;
  try {
    BRepFilletAPI_MakeFillet fillet(shape_);
    for (const TopoDS_Edge& e : edges) fillet.Add(radius, e);
    fillet.Build();
    if (!fillet.IsDone()) {
      ++dropped_;
      return false;
    }
    return offer(fillet.Shape());
  } catch (const Standard_Failure&) {
    ++dropped_;
    return false;
  }
}

bool SolidBuilder::chamfer(const std::vector<TopoDS_Edge>& edges, double distance) {
  if (edges.empty() || !(distance > 0)) return false;
  try {
    BRepFilletAPI_MakeChamfer chamfer(shape_);
    for (const TopoDS_Edge& e : edges) chamfer.Add(distance, e);
    chamfer.Build();
    if (!chamfer.IsDone()) {
      ++dropped_;
      return false;
    }
    return offer(chamfer.Shape());
  } catch (const Standard_Failure&) {
    ++dropped_;
    return false;
  }
}

TopoDS_Shape fuseTools(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepAlgoAPI_Fuse op(a, b);
  if (!op.IsDone() || op.HasErrors()) throw GenerationFailed("could not fuse feature tools");
  return op.Shape();
}

}  // namespace nvd::synth
