#pragma once
// What makes a generated part acceptable for the corpus, measured on the exact B-Rep.
#include <TopoDS_Shape.hxx>
#include <array>
#include <string>

namespace nvd::synth {

// Face surface kinds the corpus keeps; everything else (B-spline, Bezier, offset, swept) is
// "other" and disqualifies a part.
enum class FaceKind { Plane, Cylinder, Cone, Sphere, Torus, Other };
constexpr int kFaceKindCount = 6;
const char* faceKindName(FaceKind kind);  // "plane", "cylinder", ...
FaceKind faceKindOf(const TopoDS_Shape& face);

constexpr int kMinFaces = 6;
constexpr int kMaxFaces = 80;

struct PartSummary {
  int faces = 0;
  int solids = 0;
  std::array<int, kFaceKindCount> faceKinds{};  // indexed by FaceKind
  bool valid = false;                         // BRepCheck_Analyzer
  double volume = 0.0;
  int count(FaceKind kind) const { return faceKinds[size_t(kind)]; }
  bool onlyAnalyticFaces() const { return count(FaceKind::Other) == 0; }
  // Valid single solid with only analytic faces, a face count in range and positive volume.
  bool acceptable() const;
  std::string rejectionReason() const;  // empty when acceptable
};

PartSummary summarizePart(const TopoDS_Shape& shape);

int countFaces(const TopoDS_Shape& shape);
int countSolids(const TopoDS_Shape& shape);

}  // namespace nvd::synth
