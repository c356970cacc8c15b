#include "io/canonical.h"

#include "core/error.h"
#include "io/readers.h"
#include "io/validate.h"

namespace nvd::io {

namespace {

void normaliseNormals(PointCloud& cloud, const std::string& source) {
  if (cloud.normals.empty()) return;
  size_t zero = 0, first_zero = 0;
  for (size_t i = 0; i < cloud.normals.size(); ++i)
    if (cloud.normals[i].squaredNorm() == 0.0f && zero++ == 0) first_zero = i;
  if (zero == cloud.normals.size()) {
    cloud.normals.clear();
    return;
  }
  if (zero > 0)
    throw Error(source + ": normal " + std::to_string(first_zero) + " has zero length (" + std::to_string(zero) +
                " of " + std::to_string(cloud.normals.size()) + " normals are zero)");
  for (auto& n : cloud.normals) n.normalize();
}

}  // namespace

CanonicalFrame canonicalize(PointCloud& cloud, const std::string& source) {
  validatePointCloud(cloud, source);
  normaliseNormals(cloud, source);
  const CanonicalFrame frame = CanonicalFrame::fromPoints(cloud.points);
  frame.apply(cloud);  // uniform scale + shift: normal directions are unchanged
  return frame;
}

CanonicalFrame canonicalize(TriangleMesh& mesh, const std::string& source) {
  validateMesh(mesh, source);
  const CanonicalFrame frame = CanonicalFrame::fromPoints(mesh.vertices);
  frame.apply(mesh);
  return frame;
}

PointCloud loadPointCloudCanonical(const std::string& path, CanonicalFrame* frame_out) {
  PointCloud cloud = readPointCloud(path);
  const CanonicalFrame frame = canonicalize(cloud, path);
  if (frame_out) *frame_out = frame;
  return cloud;
}

TriangleMesh loadMeshCanonical(const std::string& path, CanonicalFrame* frame_out) {
  TriangleMesh mesh = readMesh(path);
  const CanonicalFrame frame = canonicalize(mesh, path);
  if (frame_out) *frame_out = frame;
  return mesh;
}

}  // namespace nvd::io
