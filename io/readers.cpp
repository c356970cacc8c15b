#include "io/readers.h"

#include "core/error.h"
#include "io/input_file.h"
#include "io/obj.h"
#include "io/off.h"
#include "io/ply.h"
#include "io/stl.h"
#include "io/xyz.h"

namespace nvd::io {

namespace {

[[noreturn]] void unknownExtension(const std::string& path, const char* expected) {
  const std::string ext = fileExtension(path);
  throw Error(path + ": unknown extension '" + (ext.empty() ? std::string("(none)") : ext) + "'; expected " +
              expected);
}

bool isMeshOnlyExtension(const std::string& ext) { return ext == ".obj" || ext == ".stl" || ext == ".off"; }

}  // namespace

const char* inputKindName(InputKind kind) {
  switch (kind) {
    case InputKind::PointCloud: return "point cloud";
    case InputKind::Mesh: return "mesh";
    case InputKind::DistanceField: return "grid (.npy: distance field, mask or labels)";
  }
  return "?";
}

InputKind detectInputKind(const std::string& path) {
  const std::string ext = fileExtension(path);
  if (ext == ".xyz" || ext == ".pts") return InputKind::PointCloud;
  if (isMeshOnlyExtension(ext)) return InputKind::Mesh;
  if (ext == ".npy") return InputKind::DistanceField;
  if (ext == ".ply") return readPlyHeaderInfo(path).count("face") > 0 ? InputKind::Mesh : InputKind::PointCloud;
  unknownExtension(path, ".ply .xyz .pts (point clouds), .obj .stl .off (meshes) or .npy (distance fields)");
}

PointCloud readPointCloud(const std::string& path) {
  const std::string ext = fileExtension(path);
  if (ext == ".ply") {
    PlyPoints ply = readPlyPoints(path);
    PointCloud cloud;
    cloud.points = std::move(ply.points);
    cloud.normals = std::move(ply.normals);
    return cloud;
  }
  if (ext == ".xyz" || ext == ".pts") return readXyz(path);
  if (isMeshOnlyExtension(ext))
    throw Error(path + ": " + ext + " is a mesh format, not a point cloud; read it as a mesh");
  unknownExtension(path, ".ply .xyz .pts for a point cloud");
}

TriangleMesh readMesh(const std::string& path) {
  const std::string ext = fileExtension(path);
  if (ext == ".ply") return readPlyMesh(path);
  if (ext == ".obj") return readObj(path);
  if (ext == ".stl") return readStl(path);
  if (ext == ".off") return readOff(path);
  if (ext == ".xyz" || ext == ".pts")
    throw Error(path + ": " + ext + " is a point cloud format, not a mesh");
  unknownExtension(path, ".ply .obj .stl .off for a mesh");
}

void writePointCloud(const std::string& path, const PointCloud& cloud) {
  const std::string ext = fileExtension(path);
  if (ext == ".ply") {
    PlyPoints ply;
    ply.points = cloud.points;
    ply.normals = cloud.normals;
    writePlyPoints(path, ply);
  } else if (ext == ".xyz") {
    writeXyz(path, cloud);
  } else if (ext == ".pts") {
    writePts(path, cloud);
  } else {
    unknownExtension(path, ".ply .xyz .pts for a point cloud");
  }
}

void writeMesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = fileExtension(path);
  if (ext == ".ply") writePlyMesh(path, mesh);
  else if (ext == ".obj") writeObj(path, mesh);
  else if (ext == ".stl") writeStlBinary(path, mesh);
  else if (ext == ".off") writeOff(path, mesh);
  else unknownExtension(path, ".ply .obj .stl .off for a mesh");
}

}  // namespace nvd::io
