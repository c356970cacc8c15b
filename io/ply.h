#pragma once
// PLY points and meshes. Reading accepts ascii, binary_little_endian and binary_big_endian,
// float or double coordinates, optional normals, and ignores properties it does not know.
// Writing is binary little endian. Every failure throws nvd::Error naming the file.
#include <map>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace nvd::io {

// A point set with optional per-point integer attributes, e.g. `primitive_index` in the
// evaluation layout (vertices.ply, curves.ply, surfaces.ply).
struct PlyPoints {
  std::vector<Vec3f> points;
  std::vector<Vec3f> normals;                          // empty or one per point
  std::map<std::string, std::vector<int>> int_props;   // each empty or one per point
};

PlyPoints readPlyPoints(const std::string& path);
void writePlyPoints(const std::string& path, const PlyPoints& points);
TriangleMesh readPlyMesh(const std::string& path);
void writePlyMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace nvd::io
