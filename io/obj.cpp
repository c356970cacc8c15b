#include "io/obj.h"

#include <limits>

#include "core/error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "io/text_tokens.h"

namespace nvd::io {

TriangleMesh readObj(const std::string& path) {
  InputFile file(path);
  TriangleMesh mesh;
  std::vector<std::string_view> tokens;
  std::vector<int64_t> corners;
  std::string_view line;
  size_t face_lines = 0;
  while (file.readLine(line)) {
    const char lead = firstNonBlank(line);
    if (lead != 'v' && lead != 'f') continue;
    splitTokens(line, tokens);
    const std::string where = "line " + std::to_string(file.lineNumber());
    if (tokens[0] == "v") {
      if (tokens.size() < 4) file.fail(where + ": vertex needs x y z (truncated or malformed)");
      float v[3];
      for (int c = 0; c < 3; ++c)
        if (!parseFloat(tokens[size_t(c) + 1], v[c]))
          file.fail(where + ": '" + std::string(tokens[size_t(c) + 1]) + "' is not a number");
      mesh.vertices.emplace_back(v[0], v[1], v[2]);
    } else if (tokens[0] == "f") {
      ++face_lines;
      corners.clear();
      const int64_t defined = int64_t(mesh.vertices.size());
      for (size_t t = 1; t < tokens.size(); ++t) {
        const std::string_view corner = tokens[t].substr(0, tokens[t].find('/'));
        int64_t index;
        if (!parseInt64(corner, index))
          file.fail(where + ": face corner '" + std::string(tokens[t]) + "' is not a vertex index");
        if (index == 0) file.fail(where + ": face index out of range: 0 (OBJ indices start at 1)");
        // Negative indices are relative to the vertices defined so far.
        const int64_t resolved = index < 0 ? defined + index : index - 1;
        if (resolved < 0 || resolved > std::numeric_limits<int>::max())
          file.fail(where + ": face index out of range: " + std::to_string(index) + " with " +
                    std::to_string(defined) + " vertices defined so far");
        corners.push_back(resolved);
      }
      if (corners.size() < 3)
        file.fail(where + ": face has " + std::to_string(corners.size()) +
                  " corners; a face needs at least 3");
      for (size_t k = 1; k + 1 < corners.size(); ++k)
        mesh.triangles.emplace_back(int(corners[0]), int(corners[k]), int(corners[k + 1]));
    }
  }
  if (face_lines == 0) file.fail("OBJ file has no faces (f lines); it is not a mesh");
  // Positive indices may legally point at vertices defined later, so they are checked last.
  const int n = int(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] >= n)
        file.fail("face index out of range: triangle " + std::to_string(t) + " uses vertex " +
                  std::to_string(mesh.triangles[t][c] + 1) + " but the file has " + std::to_string(n));
  return mesh;
}

void writeObj(const std::string& path, const TriangleMesh& mesh) {
  OutputFile out(path);
  out.text("# written by nvd\n");
  for (const auto& v : mesh.vertices) {
    out.text("v");
    for (int c = 0; c < 3; ++c) {
      out.text(" ");
      out.number(v[c]);
    }
    out.text("\n");
  }
  for (const auto& t : mesh.triangles) {
    out.text("f");
    for (int c = 0; c < 3; ++c) {
      out.text(" ");
      out.number(int64_t(t[c]) + 1);
    }
    out.text("\n");
  }
  out.close();
}

}  // namespace nvd::io
