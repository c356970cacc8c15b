#pragma once
// Wavefront OBJ meshes: "v x y z [w | r g b]" and "f" with "i", "i/t", "i//n" or "i/t/n"
// corners; negative indices count back from the latest vertex; polygons are fan-triangulated.
// Everything else (vt, vn, g, o, s, usemtl, mtllib, l, p) is ignored.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

TriangleMesh readObj(const std::string& path);
void writeObj(const std::string& path, const TriangleMesh& mesh);

}  // namespace nvd::io
