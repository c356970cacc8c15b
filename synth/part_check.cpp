#include "synth/part_check.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

namespace nvd::synth {

const char* faceKindName(FaceKind kind) {
  switch (kind) {
    case FaceKind::Plane: return "plane";
    case FaceKind::Cylinder: return "cylinder";
    case FaceKind::Cone: return "cone";
    case FaceKind::Sphere: return "sphere";
    case FaceKind::Torus: return "torus";
    case FaceKind::Other: return "other";
  }
  return "other";
}

FaceKind faceKindOf(const TopoDS_Shape& face) {
  BRepAdaptor_Surface surface(TopoDS::Face(face), Standard_False);
  switch (surface.GetType()) {
    case GeomAbs_Plane: return FaceKind::Plane;
    case GeomAbs_Cylinder: return FaceKind::Cylinder;
    case GeomAbs_Cone: return FaceKind::Cone;
    case GeomAbs_Sphere: return FaceKind::Sphere;
    case GeomAbs_Torus: return FaceKind::Torus;
    default: return FaceKind::Other;
  }
}

int countFaces(const TopoDS_Shape& shape) {
  int n = 0;
  for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next()) ++n;
  return n;
}

int countSolids(const TopoDS_Shape& shape) {
  int n = 0;
  for (TopExp_Explorer it(shape, TopAbs_SOLID); it.More(); it.Next()) ++n;
  return n;
}

PartSummary summarizePart(const TopoDS_Shape& shape) {
  PartSummary summary;
  if (shape.IsNull()) return summary;
  for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next()) {
    ++summary.faces;
    ++summary.faceKinds[size_t(faceKindOf(it.Current()))];
  }
  summary.solids = countSolids(shape);
  summary.valid = BRepCheck_Analyzer(shape).IsValid() == Standard_True;
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props);
  summary.volume = props.Mass();
  return summary;
}

std::string PartSummary::rejectionReason() const {
  if (!valid) return "BRepCheck reports an invalid shape";
  if (solids != 1) return std::to_string(solids) + " solids instead of 1";
  if (!onlyAnalyticFaces()) return std::to_string(count(FaceKind::Other)) + " non-analytic faces";
  if (faces < kMinFaces || faces > kMaxFaces)
    return std::to_string(faces) + " faces, outside [" + std::to_string(kMinFaces) + ", " +
           std::to_string(kMaxFaces) + "]";
  if (!(volume > 0.0)) return "non-positive volume";
  return {};
}

bool PartSummary::acceptable() const { return rejectionReason().empty(); }

}  // namespace nvd::synth
