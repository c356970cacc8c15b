#include "core/frame.h"

#include "core/error.h"

namespace nvd {

CanonicalFrame CanonicalFrame::fromBoundingBox(const BoundingBox& box) {
  const double diag = box.diagonal();
  if (!(diag > 0.0) || !std::isfinite(diag))
    throw Error("input is degenerate: its bounding box has zero or non-finite size");
  CanonicalFrame f;
  f.center = box.center();
  f.scale = kDiagonal / diag;
  return f;
}

CanonicalFrame CanonicalFrame::fromPoints(const std::vector<Vec3f>& points) {
  BoundingBox box;
  for (const auto& p : points) box.extend(p.cast<double>());
  return fromBoundingBox(box);
}

void CanonicalFrame::apply(PointCloud& cloud) const {
  for (auto& p : cloud.points) p = toCanonical(p.cast<double>()).cast<float>();
}

void CanonicalFrame::apply(TriangleMesh& mesh) const {
  for (auto& p : mesh.vertices) p = toCanonical(p.cast<double>()).cast<float>();
}

}  // namespace nvd
