#include "io/xyz.h"

#include "core/error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "io/text_tokens.h"

namespace nvd::io {

PointCloud readXyz(const std::string& path) {
  InputFile file(path);
  PointCloud cloud;
  // Text needs at least 6 bytes ("0 0 0\n") per point: reserve from the file size.
  cloud.points.reserve(size_t(file.size() / 24));
  std::vector<std::string_view> tokens;
  std::string_view line;
  size_t columns = 0;
  int64_t declared_count = -1;
  bool normals = false;
  bool header_skipped = false;
  uint64_t first_line = 0;
  while (file.readLine(line)) {
    // A NUL is no text: without this check a line starting with one reads as blank and its
    // point is dropped without a word.
    if (line.find('\0') != std::string_view::npos)
      file.fail("line " + std::to_string(file.lineNumber()) + " holds a NUL byte (binary data in a text file)");
    const char lead = firstNonBlank(line);
    if (lead == '\0' || lead == '#' || (lead == '/' && line.find("//") != std::string_view::npos)) continue;
    splitTokens(line, tokens, true);
    if (columns == 0) {
      // A first line of column names ("x y z", "X,Y,Z,nx,ny,nz") is a header, not data.
      if (cloud.points.empty() && declared_count < 0 && !header_skipped) {
        bool any_number = false;
        for (auto t : tokens) {
          double unused;
          any_number |= parseDouble(t, unused);
        }
        if (!any_number) {
          header_skipped = true;
          continue;
        }
      }
      int64_t count;
      if (tokens.size() == 1 && declared_count < 0 && cloud.points.empty() && parseInt64(tokens[0], count)) {
        if (count < 0) file.fail("point count line says " + std::to_string(count));
        declared_count = count;
        continue;
      }
      columns = tokens.size();
      if (columns != 3 && columns != 4 && columns != 6 && columns != 7)
        file.fail("line " + std::to_string(file.lineNumber()) + " has " + std::to_string(columns) +
                  " columns; expected 3 (x y z), 6 (x y z nx ny nz), or 4/7 (x y z intensity [r g b])");
      normals = columns == 6;
      first_line = file.lineNumber();
    }
    if (tokens.size() != columns)
      file.fail("line " + std::to_string(file.lineNumber()) + " has " + std::to_string(tokens.size()) +
                " columns but line " + std::to_string(first_line) + " has " + std::to_string(columns) +
                " (truncated or malformed file)");
    float v[6];
    const size_t used = normals ? 6 : 3;
    for (size_t c = 0; c < used; ++c)
      if (!parseFloat(tokens[c], v[c]))
        file.fail("line " + std::to_string(file.lineNumber()) + ": '" + std::string(tokens[c]) +
                  "' is not a number");
    cloud.points.emplace_back(v[0], v[1], v[2]);
    if (normals) cloud.normals.emplace_back(v[3], v[4], v[5]);
  }
  if (declared_count >= 0 && uint64_t(declared_count) != cloud.points.size()) {
    if (uint64_t(declared_count) > cloud.points.size())
      file.fail("truncated: the count line declares " + std::to_string(declared_count) +
                " points but the file has " + std::to_string(cloud.points.size()));
    file.fail("header/count mismatch: the count line declares " + std::to_string(declared_count) +
              " points but the file has " + std::to_string(cloud.points.size()));
  }
  cloud.points.shrink_to_fit();
  cloud.normals.shrink_to_fit();
  return cloud;
}

namespace {

void writeText(const std::string& path, const PointCloud& cloud, bool count_line) {
  const bool normals = cloud.hasNormals();
  if (!cloud.normals.empty() && !normals)
    throw Error(path + ": cannot write: " + std::to_string(cloud.normals.size()) + " normals for " +
                std::to_string(cloud.points.size()) + " points");
  OutputFile out(path);
  if (count_line) {
    out.number(int64_t(cloud.points.size()));
    out.text("\n");
  }
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (c) out.text(" ");
      out.number(cloud.points[i][c]);
    }
    if (normals)
      for (int c = 0; c < 3; ++c) {
        out.text(" ");
        out.number(cloud.normals[i][c]);
      }
    out.text("\n");
  }
  out.close();
}

}  // namespace

void writeXyz(const std::string& path, const PointCloud& cloud) { writeText(path, cloud, false); }
void writePts(const std::string& path, const PointCloud& cloud) { writeText(path, cloud, true); }

}  // namespace nvd::io
