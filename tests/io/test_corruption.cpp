// Damaged files must end in nvd::Error or in an exact, stated recovery, never a crash, a hang,
// any other exception, or records silently lost: many prefix lengths and a fixed set of byte
// overwrites of a valid file in each format. A read that succeeds must give
//   - PLY, OFF, binary STL, NPY (they declare their counts): the original counts exactly;
//   - ASCII STL: the original triangle count (vertices are merged by position, so a changed
//     coordinate may split or join one);
//   - OBJ and XYZ/PTS (text without counts, so a prefix cut at a line end is a valid shorter
//     file): exactly the records the damaged text still holds, counted here independently of
//     the readers: OBJ lines whose first token is "v" or "f" (OBJ readers skip statements
//     they do not know), XYZ lines holding a digit, less a first lone integer (the PTS count).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <random>
#include <sstream>

#include "io/grid_npy.h"
#include "io/input_file.h"
#include "io/npy.h"
#include "io/obj.h"
#include "io/off.h"
#include "io/ply.h"
#include "io/readers.h"
#include "io/stl.h"
#include "io/xyz.h"
#include "io_test_util.h"

namespace nvd::io {
namespace {

using test::ScratchDir;

TriangleMesh smallMesh() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {1, 4, 2}};
  return m;
}

PlyPoints smallPoints() {
  PlyPoints p;
  for (int i = 0; i < 6; ++i) {
    p.points.emplace_back(float(i), float(i * i), -float(i));
    p.normals.emplace_back(0, 0, 1);
    p.int_props["primitive_index"].push_back(i);
  }
  return p;
}

// What a successful read gave: points or vertices, and triangles (0 for clouds and grids).
struct Counts {
  size_t records = 0, triangles = 0;
};

// The lines of `bytes` (without '\r'), each split at `separators`.
std::vector<std::vector<std::string>> tokenizedLines(const std::string& bytes, const std::string& separators) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(bytes);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> tokens;
    std::string token;
    for (char c : line + ' ')
      if (separators.find(c) != std::string::npos || c == '\r') {
        if (!token.empty()) tokens.push_back(token);
        token.clear();
      } else {
        token += c;
      }
    lines.push_back(tokens);
  }
  return lines;
}

Counts objRecordsInText(const std::string& bytes) {
  Counts c;
  for (const auto& tokens : tokenizedLines(bytes, " \t")) {
    if (tokens.empty()) continue;
    c.records += tokens[0] == "v";
    c.triangles += tokens[0] == "f";  // the test meshes are triangles
  }
  return c;
}

Counts xyzRecordsInText(const std::string& bytes) {
  Counts c;
  bool first = true;
  for (const auto& tokens : tokenizedLines(bytes, " \t,;")) {
    std::string joined;
    for (const auto& t : tokens) joined += t;
    if (tokens.empty() || joined[0] == '#') continue;
    if (std::none_of(joined.begin(), joined.end(), [](char ch) { return std::isdigit((unsigned char)ch); })) continue;
    const bool lone_integer = tokens.size() == 1 && std::all_of(tokens[0].begin(), tokens[0].end(), [](char ch) {
                                return std::isdigit((unsigned char)ch) || ch == '-' || ch == '+';
                              });
    if (!(first && lone_integer)) ++c.records;
    first = false;
  }
  return c;
}

// What a successful read of `damaged` bytes must have given, from the good file's counts.
enum class Recovery {
  CountsDeclared,     // PLY, OFF, binary STL, NPY: the good file's counts
  TrianglesDeclared,  // ASCII STL: the good file's triangles
  ObjText,
  XyzText,
};

void expectRecovery(Recovery recovery, const Counts& good, const std::string& damaged_bytes, const Counts& got,
                    const std::string& what) {
  switch (recovery) {
    case Recovery::CountsDeclared:
      EXPECT_EQ(got.records, good.records) << what << " read back with other counts";
      EXPECT_EQ(got.triangles, good.triangles) << what << " read back with other counts";
      break;
    case Recovery::TrianglesDeclared:
      EXPECT_EQ(got.triangles, good.triangles) << what << " read back with another triangle count";
      break;
    case Recovery::ObjText: {
      const Counts in_text = objRecordsInText(damaged_bytes);
      EXPECT_EQ(got.records, in_text.records) << what << ": vertices read vs 'v' lines in the text";
      EXPECT_EQ(got.triangles, in_text.triangles) << what << ": faces read vs 'f' lines in the text";
      break;
    }
    case Recovery::XyzText:
      EXPECT_EQ(got.records, xyzRecordsInText(damaged_bytes).records) << what << ": points read vs lines in the text";
      break;
  }
}

// Reads every damaged variant of `path`; fails the test on anything but nvd::Error or the
// format's exact recovery.
void survivesDamage(const std::string& path, Recovery recovery, const std::function<Counts(const std::string&)>& read) {
  const std::string good = test::readBytes(path);
  ASSERT_FALSE(good.empty());
  Counts full;
  ASSERT_NO_THROW(full = read(path)) << path;
  ASSERT_GT(full.records, 0u) << path;
  const std::string damaged = path + ".damaged" + fileExtension(path);
  auto attempt = [&](const std::string& bytes, const std::string& what) {
    // Unlink rather than truncate: ext4 flushes a file truncated and rewritten on close.
    std::filesystem::remove(damaged);
    test::writeBytes(damaged, bytes);
    try {
      const Counts got = read(damaged);
      expectRecovery(recovery, full, bytes, got, path + " " + what);
    } catch (const nvd::Error&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << path << " " << what << ": non-nvd exception " << e.what();
    }
  };
  // Every prefix of the first 400 bytes (headers), then a stride through the rest.
  const size_t stride = std::max<size_t>(1, good.size() / 100);
  for (size_t n = 0; n < good.size(); n += n < 400 ? 1 : stride) attempt(good.substr(0, n), "prefix " + std::to_string(n));
  std::mt19937 random(12345);
  const char replacements[] = {'\0', '\xff', '9', '-', ' ', '\n', 'x', '\x80'};
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = good;
    const size_t at = random() % bytes.size();
    bytes[at] = replacements[random() % sizeof replacements];
    attempt(bytes, "byte " + std::to_string(at));
  }
}

Counts meshCounts(const TriangleMesh& m) { return Counts{m.vertices.size(), m.triangles.size()}; }

TEST(IoCorruption, EveryFormatFailsCleanly) {
  ScratchDir dir;
  for (PlyEncoding e : {PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian}) {
    const std::string name = dir.file("p" + std::to_string(int(e)) + ".ply");
    writePlyPoints(name, smallPoints(), e);
    survivesDamage(name, Recovery::CountsDeclared,
                   [](const std::string& p) { return Counts{readPlyPoints(p).points.size(), 0}; });
    const std::string mesh = dir.file("m" + std::to_string(int(e)) + ".ply");
    writePlyMesh(mesh, smallMesh(), e);
    survivesDamage(mesh, Recovery::CountsDeclared, [](const std::string& p) { return meshCounts(readPlyMesh(p)); });
  }
  PointCloud cloud;
  cloud.points = smallPoints().points;
  cloud.normals = smallPoints().normals;
  writeXyz(dir.file("c.xyz"), cloud);
  survivesDamage(dir.file("c.xyz"), Recovery::XyzText, [](const std::string& p) { return Counts{readXyz(p).points.size(), 0}; });
  writePts(dir.file("c.pts"), cloud);
  survivesDamage(dir.file("c.pts"), Recovery::XyzText, [](const std::string& p) { return Counts{readXyz(p).points.size(), 0}; });
  writeObj(dir.file("m.obj"), smallMesh());
  survivesDamage(dir.file("m.obj"), Recovery::ObjText, [](const std::string& p) { return meshCounts(readObj(p)); });
  writeOff(dir.file("m.off"), smallMesh());
  survivesDamage(dir.file("m.off"), Recovery::CountsDeclared, [](const std::string& p) { return meshCounts(readOff(p)); });
  writeStlBinary(dir.file("b.stl"), smallMesh());
  survivesDamage(dir.file("b.stl"), Recovery::TrianglesDeclared, [](const std::string& p) { return meshCounts(readStl(p)); });
  writeStlAscii(dir.file("a.stl"), smallMesh());
  survivesDamage(dir.file("a.stl"), Recovery::TrianglesDeclared, [](const std::string& p) { return meshCounts(readStl(p)); });
  UdfGrid udf(3, 4, 0.5f);
  writeGridNpy(dir.file("u.npy"), udf);
  survivesDamage(dir.file("u.npy"), Recovery::CountsDeclared, [](const std::string& p) {
    return Counts{readUdfNpy(p).data.size(), 0};
  });
}

}  // namespace
}  // namespace nvd::io
