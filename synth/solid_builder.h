#pragma once
// A part under construction: one solid that every feature either changes into another
// acceptable solid or leaves untouched. A feature that OCC cannot build, or whose result
// is invalid, splits the part, or brings in non-analytic faces, is dropped instead of
// spoiling the whole part; that keeps most seeds' first attempt usable.
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <stdexcept>
#include <string>
#include <vector>

namespace nvd::synth {

// Thrown when a part's base body cannot be built; generatePart retries with another sub-seed.
struct GenerationFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a family builder hands back: the solid and how many optional features it kept or
// dropped (dropped ones failed in OCC or broke validity, see SolidBuilder).
struct BuiltPart {
  TopoDS_Shape shape;
  int keptFeatures = 0;
  int droppedFeatures = 0;
};

class SolidBuilder {
 public:
  // The base body must already be acceptable, otherwise GenerationFailed.
  explicit SolidBuilder(const TopoDS_Shape& base);

  const TopoDS_Shape& shape() const { return shape_; }
  int faceCount() const { return faces_; }

  // Each returns whether the feature was kept.
  bool fuse(const TopoDS_Shape& tool);
  bool cut(const TopoDS_Shape& tool);
  bool cut(const std::vector<TopoDS_Shape>& tools);  // one boolean for disjoint tools
  bool common(const TopoDS_Shape& tool);
  bool round(const std::vector<TopoDS_Edge>& edges, double radius);
  bool chamfer(const std::vector<TopoDS_Edge>& edges, double distance);

  // Keeps `candidate` when it is one valid solid with analytic faces within the face limit.
  bool offer(const TopoDS_Shape& candidate);

  BuiltPart result() const { return {shape_, kept_, dropped_}; }
  int keptFeatures() const { return kept_; }
  int droppedFeatures() const { return dropped_; }

 private:
  bool boolean(int operation, const TopTools_ListOfShape& tools);
  TopoDS_Shape shape_;
  int faces_ = 0;
  int kept_ = 0;
  int dropped_ = 0;
};

// Boolean union of tool solids (e.g. a counterbore and its hole) before they touch the part.
TopoDS_Shape fuseTools(const TopoDS_Shape& a, const TopoDS_Shape& b);

}  // namespace nvd::synth
