#include "io/off.h"

#include "core/error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "io/text_tokens.h"

namespace nvd::io {

namespace {

// Next line with content, comments removed; false at end of file.
bool nextContentLine(InputFile& file, std::vector<std::string_view>& tokens) {
  std::string_view line;
  while (file.readLine(line)) {
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    splitTokens(line, tokens);
    if (!tokens.empty()) return true;
  }
  return false;
}

}  // namespace

TriangleMesh readOff(const std::string& path) {
  InputFile file(path);
  std::vector<std::string_view> tokens;
  if (!nextContentLine(file, tokens)) file.fail("OFF file has no content");
  const std::string_view keyword = tokens[0];
  const bool is_off = keyword == "OFF" || keyword == "COFF" || keyword == "NOFF" || keyword == "CNOFF" ||
                      keyword == "STOFF" || keyword == "STCOFF";
  if (!is_off) file.fail("not an OFF file (first line is '" + std::string(keyword.substr(0, 40)) + "', expected OFF)");
  if (tokens.size() > 1 && tokens[1] == "BINARY") file.fail("binary OFF is not supported");
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (counts.empty()) {
    if (!nextContentLine(file, tokens)) file.fail("truncated: OFF file ends before its vertex/face counts");
    counts = tokens;
  }
  int64_t nv = -1, nf = -1;
  if (counts.size() < 2 || !parseInt64(counts[0], nv) || !parseInt64(counts[1], nf) || nv < 0 || nf < 0)
    file.fail("malformed OFF counts line (expected 'vertices faces edges')");
  // A vertex line takes at least 6 bytes, a face line 8: reject impossible counts up front.
  if (uint64_t(nv) * 6 + uint64_t(nf) * 8 > file.remaining() + InputFile::kMaxLineBytes)
    file.fail("truncated: OFF counts declare " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
              " faces, more than the file can hold");
  TriangleMesh mesh;
  mesh.vertices.reserve(size_t(nv));
  mesh.triangles.reserve(size_t(nf));
  for (int64_t i = 0; i < nv; ++i) {
    if (!nextContentLine(file, tokens))
      file.fail("truncated: OFF declares " + std::to_string(nv) + " vertices, the file ends after " + std::to_string(i));
    if (tokens.size() < 3) file.fail("line " + std::to_string(file.lineNumber()) + ": vertex needs x y z");
    float v[3];
    for (int c = 0; c < 3; ++c)
      if (!parseFloat(tokens[size_t(c)], v[c]))
        file.fail("line " + std::to_string(file.lineNumber()) + ": '" + std::string(tokens[size_t(c)]) +
                  "' is not a number");
    mesh.vertices.emplace_back(v[0], v[1], v[2]);
  }
  for (int64_t f = 0; f < nf; ++f) {
    if (!nextContentLine(file, tokens))
      file.fail("truncated: OFF declares " + std::to_string(nf) + " faces, the file ends after " + std::to_string(f));
    const std::string where = "line " + std::to_string(file.lineNumber());
    int64_t n;
    if (!parseInt64(tokens[0], n) || n < 3)
      file.fail(where + ": face must start with its corner count (at least 3)");
    if (int64_t(tokens.size()) < n + 1)
      file.fail(where + ": face declares " + std::to_string(n) + " corners but lists " +
                std::to_string(tokens.size() - 1) + " (truncated or malformed)");
    std::vector<int> corners(static_cast<size_t>(n));
    for (int64_t k = 0; k < n; ++k) {
      int64_t index;
      if (!parseInt64(tokens[size_t(k + 1)], index))
        file.fail(where + ": '" + std::string(tokens[size_t(k + 1)]) + "' is not a vertex index");
      if (index < 0 || index >= nv)
        file.fail(where + ": face index out of range: " + std::to_string(index) + " with " + std::to_string(nv) +
                  " vertices");
      corners[size_t(k)] = int(index);
    }
    for (size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.emplace_back(corners[0], corners[k], corners[k + 1]);
  }
  if (nextContentLine(file, tokens))
    file.fail("header/count mismatch: line " + std::to_string(file.lineNumber()) + " follows the " +
              std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces the counts declare");
  return mesh;
}

void writeOff(const std::string& path, const TriangleMesh& mesh) {
  OutputFile out(path);
  out.text("OFF\n");
  out.number(int64_t(mesh.vertices.size()));
  out.text(" ");
  out.number(int64_t(mesh.triangles.size()));
  out.text(" 0\n");
  for (const auto& v : mesh.vertices) {
    for (int c = 0; c < 3; ++c) {
      if (c) out.text(" ");
      out.number(v[c]);
    }
    out.text("\n");
  }
  for (const auto& t : mesh.triangles) {
    out.text("3");
    for (int c = 0; c < 3; ++c) {
      out.text(" ");
      out.number(int64_t(t[c]));
    }
    out.text("\n");
  }
  out.close();
}

}  // namespace nvd::io
