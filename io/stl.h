#pragma once
// STL meshes, ascii or binary. Binary is recognised by its size (84 + 50 * triangle count),
// so a binary file whose 80-byte header happens to start with "solid" still reads as binary.
// Identical corner positions are merged into shared vertices.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

TriangleMesh readStl(const std::string& path);
// The decision readStl makes: true for text STL, false for binary (also damaged binary).
bool stlIsAscii(const std::string& path);
void writeStlBinary(const std::string& path, const TriangleMesh& mesh);
void writeStlAscii(const std::string& path, const TriangleMesh& mesh);

}  // namespace nvd::io
