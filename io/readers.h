#pragma once
// Format dispatch by file extension. Point clouds: .ply .xyz .pts; meshes: .ply .obj .stl .off.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

PointCloud readPointCloud(const std::string& path);
TriangleMesh readMesh(const std::string& path);

}  // namespace nvd::io
