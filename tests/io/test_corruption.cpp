// Damaged files must end in nvd::Error (or a successful read), never a crash, a hang or any
// other exception: many prefix lengths and a fixed set of byte overwrites of a valid file in
// each format.
#include <gtest/gtest.h>

#include <functional>
#include <random>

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

// Reads every damaged variant of `path`; fails the test on anything but nvd::Error.
void survivesDamage(const std::string& path, const std::function<void(const std::string&)>& read) {
  const std::string good = test::readBytes(path);
  ASSERT_FALSE(good.empty());
  ASSERT_NO_THROW(read(path)) << path;
  const std::string damaged = path + ".damaged" + fileExtension(path);
  auto attempt = [&](const std::string& bytes, const std::string& what) {
    // Unlink rather than truncate: ext4 flushes a file truncated and rewritten on close.
    std::filesystem::remove(damaged);
    test::writeBytes(damaged, bytes);
    try {
      read(damaged);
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

TEST(IoCorruption, EveryFormatFailsCleanly) {
  ScratchDir dir;
  for (PlyEncoding e : {PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian}) {
    const std::string name = dir.file("p" + std::to_string(int(e)) + ".ply");
    writePlyPoints(name, smallPoints(), e);
    survivesDamage(name, [](const std::string& p) { readPlyPoints(p); });
    const std::string mesh = dir.file("m" + std::to_string(int(e)) + ".ply");
    writePlyMesh(mesh, smallMesh(), e);
    survivesDamage(mesh, [](const std::string& p) { readPlyMesh(p); });
  }
  PointCloud cloud;
  cloud.points = smallPoints().points;
  cloud.normals = smallPoints().normals;
  writeXyz(dir.file("c.xyz"), cloud);
  survivesDamage(dir.file("c.xyz"), [](const std::string& p) { readXyz(p); });
  writePts(dir.file("c.pts"), cloud);
  survivesDamage(dir.file("c.pts"), [](const std::string& p) { readXyz(p); });
  writeObj(dir.file("m.obj"), smallMesh());
  survivesDamage(dir.file("m.obj"), [](const std::string& p) { readObj(p); });
  writeOff(dir.file("m.off"), smallMesh());
  survivesDamage(dir.file("m.off"), [](const std::string& p) { readOff(p); });
  writeStlBinary(dir.file("b.stl"), smallMesh());
  survivesDamage(dir.file("b.stl"), [](const std::string& p) { readStl(p); });
  writeStlAscii(dir.file("a.stl"), smallMesh());
  survivesDamage(dir.file("a.stl"), [](const std::string& p) { readStl(p); });
  UdfGrid udf(3, 4, 0.5f);
  writeGridNpy(dir.file("u.npy"), udf);
  survivesDamage(dir.file("u.npy"), [](const std::string& p) { readUdfNpy(p); });
}

}  // namespace
}  // namespace nvd::io
