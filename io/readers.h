#pragma once
// Format dispatch by file extension. Point clouds: .ply .xyz .pts; meshes: .ply .obj .stl .off.
// Distance fields (.npy) are read by io/grid_npy.h. These functions only parse; validation
// and the canonical frame are in io/validate.h and io/canonical.h.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

enum class InputKind { PointCloud, Mesh, DistanceField };

// From the extension; a .ply is a mesh when its header declares a non-empty face element.
// Throws "<path>: unknown extension ..." for anything else (and the usual missing/empty file
// errors for .ply, whose header is read).
InputKind detectInputKind(const std::string& path);
const char* inputKindName(InputKind kind);  // "point cloud", "mesh", "grid (...)"

PointCloud readPointCloud(const std::string& path);
TriangleMesh readMesh(const std::string& path);

// Writers by extension: point clouds .ply (binary) .xyz .pts; meshes .ply (binary) .obj
// .stl (binary) .off.
void writePointCloud(const std::string& path, const PointCloud& cloud);
void writeMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace nvd::io
