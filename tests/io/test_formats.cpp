// Round trips and hand-written files for XYZ/PTS, OBJ, STL and OFF, plus dispatch by extension.
#include <gtest/gtest.h>

#include "io/obj.h"
#include "io/off.h"
#include "io/readers.h"
#include "io/stl.h"
#include "io/xyz.h"
#include "io_test_util.h"

namespace nvd::io {
namespace {

using test::expectError;
using test::ScratchDir;
using test::writeBytes;

PointCloud sampleCloud(size_t n, bool normals) {
  PointCloud c;
  for (size_t i = 0; i < n; ++i) {
    const float t = float(i);
    c.points.emplace_back(std::sin(t) * 12.5f, 1e-3f * t, -7.0f + 1.0f / (1.0f + t));
    if (normals) c.normals.emplace_back(std::cos(t), 0.0f, -std::sin(t));
  }
  return c;
}

// A unit cube with shared vertices: 8 vertices, 12 triangles.
TriangleMesh cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(float(i & 1), float((i >> 1) & 1), 2.5f * float((i >> 2) & 1));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

void expectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << i;
  for (size_t i = 0; i < a.normals.size(); ++i) EXPECT_EQ(a.normals[i], b.normals[i]) << i;
}

void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]) << i;
  for (size_t i = 0; i < a.triangles.size(); ++i) EXPECT_EQ(a.triangles[i], b.triangles[i]) << i;
}

// STL stores corner positions only, so welded vertices come back in first-use order: compare
// each triangle's corner positions and the welded vertex count.
void expectSameTriangles(const TriangleMesh& read, const TriangleMesh& written) {
  EXPECT_EQ(read.vertices.size(), written.vertices.size());
  ASSERT_EQ(read.triangles.size(), written.triangles.size());
  for (size_t i = 0; i < read.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(read.vertices[size_t(read.triangles[i][c])], written.vertices[size_t(written.triangles[i][c])]) << i;
}

TEST(IoTextClouds, XyzAndPtsRoundTripWithAndWithoutNormals) {
  ScratchDir dir;
  for (bool normals : {false, true}) {
    const PointCloud cloud = sampleCloud(150, normals);
    writeXyz(dir.file("c.xyz"), cloud);
    expectSameCloud(readXyz(dir.file("c.xyz")), cloud);
    writePts(dir.file("c.pts"), cloud);
    EXPECT_EQ(test::readBytes(dir.file("c.pts")).substr(0, 4), "150\n");
    expectSameCloud(readXyz(dir.file("c.pts")), cloud);
    // Dispatch by extension gives the same result.
    writePointCloud(dir.file("d.ply"), cloud);
    expectSameCloud(readPointCloud(dir.file("d.ply")), cloud);
  }
}

TEST(IoTextClouds, SeparatorsCommentsAndPtsIntensityColumns) {
  ScratchDir dir;
  writeBytes(dir.file("a.xyz"), "# comment\n1,2,3\r\n\n  4;5;6\n7\t8\t+9e0\n");
  const PointCloud a = readXyz(dir.file("a.xyz"));
  ASSERT_EQ(a.points.size(), 3u);
  EXPECT_EQ(a.points[2], Vec3f(7, 8, 9));
  EXPECT_FALSE(a.hasNormals());
  writeBytes(dir.file("named.xyz"), "X,Y,Z,nx,ny,nz\n1,2,3,0,0,1\n");
  const PointCloud named = readXyz(dir.file("named.xyz"));
  ASSERT_EQ(named.points.size(), 1u);
  EXPECT_EQ(named.normals[0], Vec3f(0, 0, 1));
  writeBytes(dir.file("b.pts"), "2\n1 2 3 -500 10 20 30\n4 5 6 12 1 2 3\n");
  const PointCloud b = readXyz(dir.file("b.pts"));
  ASSERT_EQ(b.points.size(), 2u);
  EXPECT_EQ(b.points[1], Vec3f(4, 5, 6));
  EXPECT_FALSE(b.hasNormals());
}

TEST(IoTextClouds, BadFiles) {
  ScratchDir dir;
  auto read = [](const std::string& p) { return [p] { readXyz(p); }; };
  writeBytes(dir.file("cut.xyz"), "1 2 3\n4 5 6\n7 8\n");
  expectError(read(dir.file("cut.xyz")), dir.file("cut.xyz"), "truncated");
  writeBytes(dir.file("count.pts"), "5\n1 2 3\n4 5 6\n");
  expectError(read(dir.file("count.pts")), dir.file("count.pts"), "truncated");
  writeBytes(dir.file("more.pts"), "1\n1 2 3\n4 5 6\n");
  expectError(read(dir.file("more.pts")), dir.file("more.pts"), "header/count mismatch");
  writeBytes(dir.file("cols.xyz"), "1 2 3 4 5\n");
  expectError(read(dir.file("cols.xyz")), dir.file("cols.xyz"), "has 5 columns");
  writeBytes(dir.file("word.xyz"), "1 2 three\n");
  expectError(read(dir.file("word.xyz")), dir.file("word.xyz"), "is not a number");
  writeBytes(dir.file("binary.xyz"), std::string(size_t(3) << 20, '\x7f'));
  expectError(read(dir.file("binary.xyz")), dir.file("binary.xyz"), "longer than 1 MiB");
}

TEST(IoObj, RoundTripAndCornerFormsNegativeIndicesPolygons) {
  ScratchDir dir;
  writeObj(dir.file("cube.obj"), cube());
  expectSameMesh(readObj(dir.file("cube.obj")), cube());

  writeBytes(dir.file("forms.obj"),
             "# corner forms\nmtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
             "vt 0 0\nvn 0 0 1\ng quad\nusemtl m\ns off\nf 1/1/1 2/1/1 3//1 4\n"
             "v 0 0 1 0.5 0.5 0.5\nf -5 -4 -1\nl 1 2\n");
  const TriangleMesh m = readObj(dir.file("forms.obj"));
  ASSERT_EQ(m.vertices.size(), 5u);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(0, 1, 4));  // -5,-4,-1 with 5 vertices defined
  EXPECT_EQ(m.vertices[4], Vec3f(0, 0, 1));
}

TEST(IoObj, BadFiles) {
  ScratchDir dir;
  auto read = [](const std::string& p) { return [p] { readObj(p); }; };
  writeBytes(dir.file("neg.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  expectError(read(dir.file("neg.obj")), dir.file("neg.obj"), "face index out of range");
  writeBytes(dir.file("zero.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expectError(read(dir.file("zero.obj")), dir.file("zero.obj"), "face index out of range");
  writeBytes(dir.file("big.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  expectError(read(dir.file("big.obj")), dir.file("big.obj"), "face index out of range");
  writeBytes(dir.file("noface.obj"), "v 0 0 0\nv 1 0 0\n");
  expectError(read(dir.file("noface.obj")), dir.file("noface.obj"), "has no faces");
  writeBytes(dir.file("cutv.obj"), "v 0 0 0\nv 1 0\n");
  expectError(read(dir.file("cutv.obj")), dir.file("cutv.obj"), "truncated");
  writeBytes(dir.file("edge.obj"), "v 0 0 0\nv 1 0 0\nf 1 2\n");
  expectError(read(dir.file("edge.obj")), dir.file("edge.obj"), "at least 3");
}

TEST(IoStl, BinaryAndAsciiRoundTripsWeldSharedVertices) {
  ScratchDir dir;
  writeStlBinary(dir.file("b.stl"), cube());
  EXPECT_EQ(test::readBytes(dir.file("b.stl")).size(), 84u + 50u * 12u);
  expectSameTriangles(readStl(dir.file("b.stl")), cube());
  writeStlAscii(dir.file("a.stl"), cube());
  EXPECT_TRUE(stlIsAscii(dir.file("a.stl")));
  EXPECT_FALSE(stlIsAscii(dir.file("b.stl")));
  expectSameTriangles(readStl(dir.file("a.stl")), cube());
  writeMesh(dir.file("c.stl"), cube());
  expectSameTriangles(readMesh(dir.file("c.stl")), cube());
}

TEST(IoStl, BinaryWhoseHeaderStartsWithSolid) {
  ScratchDir dir;
  std::string bytes = "solid binary file from a careless exporter";
  bytes.resize(80, ' ');
  test::appendLittleEndian<uint32_t>(bytes, 1);
  const float record[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float f : record) test::appendLittleEndian<float>(bytes, f);
  test::appendLittleEndian<uint16_t>(bytes, 0);
  writeBytes(dir.file("solid.stl"), bytes);
  EXPECT_FALSE(stlIsAscii(dir.file("solid.stl")));
  const TriangleMesh m = readStl(dir.file("solid.stl"));
  ASSERT_EQ(m.triangles.size(), 1u);
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[1], Vec3f(1, 0, 0));
  // The same file cut short is reported as truncated binary, not as bad ascii.
  writeBytes(dir.file("solid_cut.stl"), bytes.substr(0, bytes.size() - 10));
  expectError([&] { readStl(dir.file("solid_cut.stl")); }, dir.file("solid_cut.stl"), "truncated binary STL");
}

TEST(IoStl, AsciiWithUtf8SolidName) {
  ScratchDir dir;
  writeBytes(dir.file("u.stl"),
             "solid Halterung \xc3\x9f\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
             "vertex 0 1 0\nendloop\nendfacet\nendsolid\n");
  EXPECT_EQ(readStl(dir.file("u.stl")).triangles.size(), 1u);
}

TEST(IoStl, BadFiles) {
  ScratchDir dir;
  auto read = [](const std::string& p) { return [p] { readStl(p); }; };
  writeBytes(dir.file("tiny.stl"), std::string(40, '\0'));
  expectError(read(dir.file("tiny.stl")), dir.file("tiny.stl"), "truncated binary STL");
  std::string header(80, '\0');
  test::appendLittleEndian<uint32_t>(header, 3);
  writeBytes(dir.file("short.stl"), header + std::string(100, '\0'));
  expectError(read(dir.file("short.stl")), dir.file("short.stl"), "truncated binary STL");
  writeBytes(dir.file("long.stl"), header + std::string(200, '\0'));
  expectError(read(dir.file("long.stl")), dir.file("long.stl"), "header/count mismatch");
  writeBytes(dir.file("cut.stl"), "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n");
  expectError(read(dir.file("cut.stl")), dir.file("cut.stl"), "truncated ascii STL");
  writeBytes(dir.file("word.stl"), "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n");
  expectError(read(dir.file("word.stl")), dir.file("word.stl"), "is not a number");
}

TEST(IoOff, RoundTripAndVariants) {
  ScratchDir dir;
  writeOff(dir.file("cube.off"), cube());
  expectSameMesh(readOff(dir.file("cube.off")), cube());
  writeMesh(dir.file("cube2.off"), cube());
  expectSameMesh(readMesh(dir.file("cube2.off")), cube());
  writeBytes(dir.file("quad.off"),
             "OFF 5 2 0 # counts on the header line\n# comment\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n\n0 0 1\n"
             "4 0 1 2 3 255 0 0\n3 0 1 4\n");
  const TriangleMesh m = readOff(dir.file("quad.off"));
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(0, 1, 4));
}

TEST(IoOff, BadFiles) {
  ScratchDir dir;
  auto read = [](const std::string& p) { return [p] { readOff(p); }; };
  writeBytes(dir.file("magic.off"), "PLY\n3 1 0\n");
  expectError(read(dir.file("magic.off")), dir.file("magic.off"), "not an OFF file");
  writeBytes(dir.file("cut.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  expectError(read(dir.file("cut.off")), dir.file("cut.off"), "truncated");
  writeBytes(dir.file("cutface.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n");
  expectError(read(dir.file("cutface.off")), dir.file("cutface.off"), "truncated");
  writeBytes(dir.file("range.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  expectError(read(dir.file("range.off")), dir.file("range.off"), "face index out of range");
  writeBytes(dir.file("extra.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n");
  expectError(read(dir.file("extra.off")), dir.file("extra.off"), "header/count mismatch");
  writeBytes(dir.file("huge.off"), "OFF\n999999999999 1 0\n0 0 0\n");
  expectError(read(dir.file("huge.off")), dir.file("huge.off"), "truncated");
}

TEST(IoDispatch, ExtensionsKindsAndWrongUses) {
  ScratchDir dir;
  writeMesh(dir.file("m.ply"), cube());
  writePointCloud(dir.file("p.ply"), sampleCloud(10, false));
  writeMesh(dir.file("m.obj"), cube());
  EXPECT_EQ(detectInputKind(dir.file("m.ply")), InputKind::Mesh);
  EXPECT_EQ(detectInputKind(dir.file("p.ply")), InputKind::PointCloud);
  EXPECT_EQ(detectInputKind(dir.file("M.OBJ")), InputKind::Mesh);  // by extension only
  EXPECT_EQ(detectInputKind(dir.file("x.npy")), InputKind::DistanceField);
  expectSameMesh(readMesh(dir.file("m.ply")), cube());
  expectSameMesh(readMesh(dir.file("m.obj")), cube());
  writeBytes(dir.file("part.step"), "ISO-10303-21;");
  expectError([&] { readPointCloud(dir.file("part.step")); }, dir.file("part.step"), "unknown extension '.step'");
  expectError([&] { readMesh(dir.file("part.step")); }, dir.file("part.step"), "unknown extension '.step'");
  expectError([&] { detectInputKind(dir.file("noext")); }, dir.file("noext"), "unknown extension '(none)'");
  expectError([&] { readPointCloud(dir.file("m.obj")); }, dir.file("m.obj"), "is a mesh format");
  expectError([&] { readMesh(dir.file("missing.stl")); }, dir.file("missing.stl"), "file not found");
  writeBytes(dir.file("empty.off"), "");
  expectError([&] { readMesh(dir.file("empty.off")); }, dir.file("empty.off"), "file is empty");
}

}  // namespace
}  // namespace nvd::io
