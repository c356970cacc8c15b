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

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

// What a PLY header declares, without reading the body (for `nvd info` and format sniffing).
struct PlyHeaderInfo {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<std::pair<std::string, uint64_t>> elements;  // name, count, in file order
  std::vector<std::string> vertex_properties;
  uint64_t count(const std::string& element) const;        // 0 if absent
};
PlyHeaderInfo readPlyHeaderInfo(const std::string& path);

// Vertices with x/y/z, nx/ny/nz when all three exist, and every other integer-typed scalar
// vertex property in int_props. Faces and other elements are skipped.
PlyPoints readPlyPoints(const std::string& path);
// Vertices plus the `face` element's vertex_indices (or vertex_index) list, polygons
// fan-triangulated. Throws if there is no face element or an index is out of range.
TriangleMesh readPlyMesh(const std::string& path);

// Binary little endian; x/y/z (and nx/ny/nz) as float, int_props as int.
void writePlyPoints(const std::string& path, const PlyPoints& points);
void writePlyPoints(const std::string& path, const PlyPoints& points, PlyEncoding encoding);
// Vertices as float, faces as `list uchar int vertex_indices`.
void writePlyMesh(const std::string& path, const TriangleMesh& mesh);
void writePlyMesh(const std::string& path, const TriangleMesh& mesh, PlyEncoding encoding);

}  // namespace nvd::io
