#include "io/canonical.h"

#include <fstream>
#include <nlohmann/json.hpp>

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

CanonicalFrame canonicalize(PointCloud& cloud, const std::string& source, const CanonicalFrame* given_frame) {
  validatePointCloud(cloud, source);
  normaliseNormals(cloud, source);
  const CanonicalFrame frame = given_frame ? *given_frame : CanonicalFrame::fromPoints(cloud.points);
  frame.apply(cloud);  // uniform scale + shift: normal directions are unchanged
  return frame;
}

CanonicalFrame canonicalize(TriangleMesh& mesh, const std::string& source, const CanonicalFrame* given_frame) {
  validateMesh(mesh, source);
  const CanonicalFrame frame = given_frame ? *given_frame : CanonicalFrame::fromPoints(mesh.vertices);
  frame.apply(mesh);
  return frame;
}

PointCloud loadPointCloudCanonical(const std::string& path, CanonicalFrame* frame_out,
                                   const CanonicalFrame* given_frame) {
  PointCloud cloud = readPointCloud(path);
  const CanonicalFrame frame = canonicalize(cloud, path, given_frame);
  if (frame_out) *frame_out = frame;
  return cloud;
}

TriangleMesh loadMeshCanonical(const std::string& path, CanonicalFrame* frame_out,
                               const CanonicalFrame* given_frame) {
  TriangleMesh mesh = readMesh(path);
  const CanonicalFrame frame = canonicalize(mesh, path, given_frame);
  if (frame_out) *frame_out = frame;
  return mesh;
}

CanonicalFrame readFrameJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": frame file not found or cannot be opened");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw Error(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  const nlohmann::json& f = j.contains("grid_frame") ? j["grid_frame"] : j;
  CanonicalFrame frame;
  try {
    const auto c = f.at("center").get<std::vector<double>>();
    if (c.size() != 3) throw Error("");
    frame.center = Vec3d(c[0], c[1], c[2]);
    frame.scale = f.at("scale").get<double>();
  } catch (const std::exception&) {
    throw Error(path + ": no frame in it (needs \"center\": [x, y, z] and \"scale\", at the top or under \"grid_frame\")");
  }
  if (!frame.center.allFinite() || !(frame.scale > 0) || !std::isfinite(frame.scale))
    throw Error(path + ": the frame's centre must be finite and its scale positive");
  return frame;
}

}  // namespace nvd::io
