#include <gtest/gtest.h>

#include "io/ply.h"
#include "io_test_util.h"

namespace nvd::io {
namespace {

using test::expectError;
using test::ScratchDir;
using test::writeBytes;

PlyPoints samplePoints(size_t n) {
  PlyPoints p;
  for (size_t i = 0; i < n; ++i) {
    const float t = float(i);
    p.points.emplace_back(0.1f * t, -3.25f + 1e-3f * t, 1e5f + t / 7.0f);
    p.normals.emplace_back(std::cos(t), std::sin(t), 0.0f);
    p.int_props["primitive_index"].push_back(int(i % 5) - 1);
  }
  return p;
}

TriangleMesh sampleMesh() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.5f}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

class IoPlyRoundTrip : public ::testing::TestWithParam<PlyEncoding> {};

TEST_P(IoPlyRoundTrip, PointsWithNormalsAndIntProperties) {
  ScratchDir dir;
  const std::string path = dir.file("points.ply");
  const PlyPoints written = samplePoints(257);
  writePlyPoints(path, written, GetParam());
  const PlyPoints read = readPlyPoints(path);
  ASSERT_EQ(read.points.size(), written.points.size());
  ASSERT_EQ(read.normals.size(), written.normals.size());
  ASSERT_EQ(read.int_props.count("primitive_index"), 1u);
  for (size_t i = 0; i < written.points.size(); ++i) {
    EXPECT_EQ(read.points[i], written.points[i]) << i;  // bit-exact in every encoding
    EXPECT_EQ(read.normals[i], written.normals[i]) << i;
    EXPECT_EQ(read.int_props.at("primitive_index")[i], written.int_props.at("primitive_index")[i]);
  }
}

TEST_P(IoPlyRoundTrip, Mesh) {
  ScratchDir dir;
  const std::string path = dir.file("mesh.ply");
  const TriangleMesh written = sampleMesh();
  writePlyMesh(path, written, GetParam());
  const TriangleMesh read = readPlyMesh(path);
  ASSERT_EQ(read.vertices.size(), 4u);
  ASSERT_EQ(read.triangles.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(read.vertices[i], written.vertices[i]);
    EXPECT_EQ(read.triangles[i], written.triangles[i]);
  }
  // The mesh's vertices are also readable as a point set.
  EXPECT_EQ(readPlyPoints(path).points.size(), 4u);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, IoPlyRoundTrip,
                         ::testing::Values(PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian,
                                           PlyEncoding::BinaryBigEndian));

TEST(IoPlyRead, BigEndianDoublesWithMixedPropertiesFromConstructedBytes) {
  ScratchDir dir;
  const std::string path = dir.file("be.ply");
  std::string bytes =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment hand-made\r\nelement vertex 3\r\n"
      "property double x\r\nproperty uchar red\r\nproperty double y\r\nproperty short label\r\n"
      "property double z\r\nproperty float nx\r\nproperty float ny\r\nproperty float nz\r\n"
      "element face 1\r\nproperty uchar flags\r\nproperty list uint int vertex_index\r\n"
      "element extra 2\r\nproperty list uchar float values\r\nend_header\r\n";
  const double xyz[3][3] = {{1.5, -2.0, 3.0}, {4.0, 5.25, -6.0}, {0.0, 0.0, 1e-3}};
  for (int i = 0; i < 3; ++i) {
    test::appendBigEndian<double>(bytes, xyz[i][0]);
    test::appendBigEndian<uint8_t>(bytes, uint8_t(200 + i));
    test::appendBigEndian<double>(bytes, xyz[i][1]);
    test::appendBigEndian<int16_t>(bytes, int16_t(-300 * i));
    test::appendBigEndian<double>(bytes, xyz[i][2]);
    test::appendBigEndian<float>(bytes, 0.0f);
    test::appendBigEndian<float>(bytes, 1.0f);
    test::appendBigEndian<float>(bytes, float(i));
  }
  test::appendBigEndian<uint8_t>(bytes, 7);
  test::appendBigEndian<uint32_t>(bytes, 3);
  for (int v : {2, 0, 1}) test::appendBigEndian<int32_t>(bytes, v);
  for (int e = 0; e < 2; ++e) {
    test::appendBigEndian<uint8_t>(bytes, uint8_t(e + 1));
    for (int k = 0; k <= e; ++k) test::appendBigEndian<float>(bytes, 9.0f);
  }
  writeBytes(path, bytes);

  const PlyPoints p = readPlyPoints(path);
  ASSERT_EQ(p.points.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(p.points[size_t(i)], Vec3f(float(xyz[i][0]), float(xyz[i][1]), float(xyz[i][2])));
  ASSERT_EQ(p.normals.size(), 3u);
  EXPECT_EQ(p.normals[2], Vec3f(0, 1, 2));
  EXPECT_EQ(p.int_props.at("red"), (std::vector<int>{200, 201, 202}));
  EXPECT_EQ(p.int_props.at("label"), (std::vector<int>{0, -300, -600}));

  const TriangleMesh m = readPlyMesh(path);
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(2, 0, 1));
}

TEST(IoPlyRead, AsciiPolygonsAreFanTriangulatedAndPointsWithoutNormals) {
  ScratchDir dir;
  const std::string path = dir.file("quad.ply");
  writeBytes(path,
             "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
             "property float z\nproperty int primitive_index\nelement face 1\n"
             "property list uchar int vertex_indices\nend_header\n"
             "0 0 0 1\n1 0 0 1\n1 1 0 2\n0 1 0 2\n0.5 0.5 +1e0 3\n5 0 1 2 3 4\n");
  const TriangleMesh m = readPlyMesh(path);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(0, 3, 4));
  EXPECT_EQ(m.vertices[4], Vec3f(0.5f, 0.5f, 1.0f));
  const PlyPoints p = readPlyPoints(path);
  EXPECT_TRUE(p.normals.empty());
  EXPECT_EQ(p.int_props.at("primitive_index"), (std::vector<int>{1, 1, 2, 2, 3}));
}

const char* kTwoPointHeader =
    "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n";

TEST(IoPlyErrors, EachBadFileNamesTheFileAndTheProblem) {
  ScratchDir dir;
  auto points = [](const std::string& path) { return [path] { readPlyPoints(path); }; };
  auto mesh = [](const std::string& path) { return [path] { readPlyMesh(path); }; };

  expectError(points(dir.file("missing.ply")), dir.file("missing.ply"), "file not found");

  writeBytes(dir.file("empty.ply"), "");
  expectError(points(dir.file("empty.ply")), dir.file("empty.ply"), "file is empty");

  writeBytes(dir.file("magic.ply"), "solid x\nfacet\n");
  expectError(points(dir.file("magic.ply")), dir.file("magic.ply"), "not a PLY file");

  writeBytes(dir.file("noend.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  expectError(points(dir.file("noend.ply")), dir.file("noend.ply"), "no end_header");

  writeBytes(dir.file("badtype.ply"),
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n");
  expectError(points(dir.file("badtype.ply")), dir.file("badtype.ply"), "unknown property");

  writeBytes(dir.file("noz.ply"),
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
  expectError(points(dir.file("noz.ply")), dir.file("noz.ply"), "lacks an x, y or z");

  // Binary: header promises 2 vertices (24 bytes), only 20 follow.
  writeBytes(dir.file("short.ply"), std::string(kTwoPointHeader) + std::string(20, '\0'));
  expectError(points(dir.file("short.ply")), dir.file("short.ply"), "truncated");

  writeBytes(dir.file("short_ascii.ply"),
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nend_header\n0 0 0\n1 1 1\n2 2\n");
  expectError(points(dir.file("short_ascii.ply")), dir.file("short_ascii.ply"), "truncated");

  writeBytes(dir.file("long_ascii.ply"),
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
             "property float z\nend_header\n0 0 0\n1 1 1\n");
  expectError(points(dir.file("long_ascii.ply")), dir.file("long_ascii.ply"), "header/count mismatch");

  writeBytes(dir.file("long.ply"), std::string(kTwoPointHeader) + std::string(36, '\1'));
  expectError(points(dir.file("long.ply")), dir.file("long.ply"), "header/count mismatch");

  // A huge declared count must fail fast as truncation, not try to allocate.
  writeBytes(dir.file("huge.ply"),
             "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n" + std::string(12, '\0'));
  expectError(points(dir.file("huge.ply")), dir.file("huge.ply"), "truncated");

  writeBytes(dir.file("word.ply"),
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
             "property float z\nend_header\n0 zero 0\n");
  expectError(points(dir.file("word.ply")), dir.file("word.ply"), "is not a number");

  const std::string face_header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  writeBytes(dir.file("range.ply"), face_header + "3 0 1 3\n");
  expectError(mesh(dir.file("range.ply")), dir.file("range.ply"), "face index out of range");
  writeBytes(dir.file("negative.ply"), face_header + "3 0 -1 2\n");
  expectError(mesh(dir.file("negative.ply")), dir.file("negative.ply"), "face index out of range");
  writeBytes(dir.file("twogon.ply"), face_header + "2 0 1\n");
  expectError(mesh(dir.file("twogon.ply")), dir.file("twogon.ply"), "at least 3");
  writeBytes(dir.file("short_face.ply"), face_header + "3 0 1\n");
  expectError(mesh(dir.file("short_face.ply")), dir.file("short_face.ply"), "truncated");

  writeBytes(dir.file("cloud.ply"), std::string(kTwoPointHeader) + std::string(24, '\0'));
  expectError(mesh(dir.file("cloud.ply")), dir.file("cloud.ply"), "no face element");
}

}  // namespace
}  // namespace nvd::io
