#pragma once
// Input checks shared by every command: each failure is one nvd::Error line that names the
// source and the problem.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

constexpr size_t kMinPoints = 100;
// A cloud or mesh whose second (third) principal spread is below this fraction of its bbox
// diagonal is collinear (coplanar). Exactly flat float data lands near 1e-7; a 0.1 mm shim on
// a 200 mm part still has about 2e-4, so real thin parts pass.
constexpr double kFlatnessTolerance = 1e-5;

struct ShapeExtent {
  BoundingBox box;
  Vec3d spread = Vec3d::Zero();  // principal standard deviations, largest first (user units)
  Vec3d axes[3];                 // matching principal directions
  double diagonal() const { return box.diagonal(); }
};

// Bounding box and PCA of the points (double precision, centred covariance).
ShapeExtent measureExtent(const std::vector<Vec3f>& points);

// Finite coordinates, >= kMinPoints points, not coincident/collinear/coplanar; normals, when
// present, must be finite (zero-length normals are handled by the canonical loader).
void validatePointCloud(const PointCloud& cloud, const std::string& source);
// Triangles present, indices in range, finite vertices, 3D extent.
void validateMesh(const TriangleMesh& mesh, const std::string& source);

}  // namespace nvd::io
