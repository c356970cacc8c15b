#include <gtest/gtest.h>

#include <cmath>

#include "io/grid_npy.h"
#include "io/npy.h"
#include "io_test_util.h"

namespace nvd::io {
namespace {

using test::expectError;
using test::ScratchDir;
using test::writeBytes;

// A version-1 file with the given header dict and payload, built by hand.
std::string npyBytes(const std::string& dict, const std::string& payload, uint8_t major = 1) {
  std::string header = dict;
  const size_t preamble = major == 1 ? 10 : 12;
  while ((preamble + header.size() + 1) % 64) header += ' ';
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes.push_back(char(major));
  bytes.push_back('\0');
  if (major == 1) test::appendLittleEndian<uint16_t>(bytes, uint16_t(header.size()));
  else test::appendLittleEndian<uint32_t>(bytes, uint32_t(header.size()));
  return bytes + header + payload;
}

TEST(IoNpy, RoundTripFloatIntByte) {
  ScratchDir dir;
  const std::vector<size_t> shape = {2, 3, 4};
  std::vector<float> f(24);
  std::vector<int32_t> i(24);
  std::vector<uint8_t> u(24);
  for (int k = 0; k < 24; ++k) {
    f[size_t(k)] = std::ldexp(float(k) - 7.3f, k - 12);
    i[size_t(k)] = (k - 12) * 1000003;
    u[size_t(k)] = uint8_t(k * 11);
  }
  writeNpy(dir.file("f.npy"), shape, f.data());
  writeNpy(dir.file("i.npy"), shape, i.data());
  writeNpy(dir.file("u.npy"), shape, u.data());
  const NpyArray af = readNpy(dir.file("f.npy"));
  EXPECT_EQ(af.dtype, "<f4");
  EXPECT_EQ(af.shape, shape);
  EXPECT_EQ(af.elementCount(), 24u);
  EXPECT_EQ(af.asFloat(), f);
  EXPECT_EQ(readNpy(dir.file("i.npy")).asInt32(), i);
  EXPECT_EQ(readNpy(dir.file("u.npy")).asUint8(), u);
  EXPECT_THROW(af.asInt32(), nvd::Error);
  // The header is what numpy writes: padded so the data starts on a 64-byte boundary.
  const std::string raw = test::readBytes(dir.file("f.npy"));
  EXPECT_EQ(raw.size() % 64, (24 * 4) % 64);
  EXPECT_NE(raw.find("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3, 4), }"), std::string::npos);
}

TEST(IoNpy, OneDimensionalShapeAndScalar) {
  ScratchDir dir;
  const float v[3] = {1, 2, 3};
  writeNpy(dir.file("v.npy"), {3}, v);
  EXPECT_NE(test::readBytes(dir.file("v.npy")).find("(3,)"), std::string::npos);
  EXPECT_EQ(readNpy(dir.file("v.npy")).shape, (std::vector<size_t>{3}));
  writeNpy(dir.file("s.npy"), {}, v);
  EXPECT_EQ(readNpy(dir.file("s.npy")).asFloat(), (std::vector<float>{1}));
}

TEST(IoNpy, BigEndianAndVersion2FromConstructedBytes) {
  ScratchDir dir;
  std::string payload;
  test::appendBigEndian<float>(payload, 1.5f);
  test::appendBigEndian<float>(payload, -2.0f);
  writeBytes(dir.file("be.npy"),
             npyBytes("{'descr': '>f4', 'fortran_order': False, 'shape': (2,), }", payload, 2));
  const NpyArray a = readNpy(dir.file("be.npy"));
  EXPECT_EQ(a.dtype, "<f4");
  EXPECT_EQ(a.asFloat(), (std::vector<float>{1.5f, -2.0f}));
}

TEST(IoNpy, NumpyBoolReadsAsUint8Mask) {
  ScratchDir dir;
  writeBytes(dir.file("bool.npy"), npyBytes("{'descr': '|b1', 'fortran_order': False, 'shape': (2, 2, 2), }",
                                            std::string("\1\0\0\0\0\0\0\1", 8)));
  const BoundaryMask mask = readBoundaryMaskNpy(dir.file("bool.npy"));
  EXPECT_EQ(mask.resolution, 2);
  EXPECT_EQ(mask.at(0, 0, 0), 1);
  EXPECT_EQ(mask.at(1, 1, 1), 1);
  EXPECT_EQ(mask.at(1, 0, 1), 0);
}

TEST(IoNpy, BadFilesNameTheFileAndTheProblem) {
  ScratchDir dir;
  auto read = [](const std::string& path) { return [path] { readNpy(path); }; };
  const std::string four_floats(16, '\0');

  expectError(read(dir.file("missing.npy")), dir.file("missing.npy"), "file not found");
  writeBytes(dir.file("empty.npy"), "");
  expectError(read(dir.file("empty.npy")), dir.file("empty.npy"), "file is empty");
  writeBytes(dir.file("magic.npy"), "PK\3\4 this is a zip, not npy");
  expectError(read(dir.file("magic.npy")), dir.file("magic.npy"), "bad magic");
  writeBytes(dir.file("version.npy"), npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }", four_floats, 9));
  expectError(read(dir.file("version.npy")), dir.file("version.npy"), "unsupported npy format version");
  writeBytes(dir.file("dict.npy"), npyBytes("descr <f4 shape 4", four_floats));
  expectError(read(dir.file("dict.npy")), dir.file("dict.npy"), "malformed npy header");
  writeBytes(dir.file("noshape.npy"), npyBytes("{'descr': '<f4', 'fortran_order': False, }", four_floats));
  expectError(read(dir.file("noshape.npy")), dir.file("noshape.npy"), "malformed npy header");
  writeBytes(dir.file("f8.npy"), npyBytes("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", four_floats));
  expectError(read(dir.file("f8.npy")), dir.file("f8.npy"), "unsupported npy dtype '<f8'");
  writeBytes(dir.file("fortran.npy"), npyBytes("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }", four_floats));
  expectError(read(dir.file("fortran.npy")), dir.file("fortran.npy"), "Fortran order");
  writeBytes(dir.file("short.npy"), npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (5,), }", four_floats));
  expectError(read(dir.file("short.npy")), dir.file("short.npy"), "truncated npy data");
  writeBytes(dir.file("long.npy"), npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (3,), }", four_floats));
  expectError(read(dir.file("long.npy")), dir.file("long.npy"), "size mismatch");
  writeBytes(dir.file("header_cut.npy"), npyBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }", "").substr(0, 30));
  expectError(read(dir.file("header_cut.npy")), dir.file("header_cut.npy"), "truncated npy header");
}

TEST(IoUdfNpy, ReadsOneAndFourChannelGridsInNodeOrder) {
  ScratchDir dir;
  UdfGrid written(3, 4);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 4; ++c) written.at(i, j, k, c) = float(100 * i + 10 * j + k) + 0.25f * float(c);
  writeGridNpy(dir.file("udf4.npy"), written);
  EXPECT_EQ(readNpy(dir.file("udf4.npy")).shape, (std::vector<size_t>{3, 3, 3, 4}));
  const UdfGrid read = readUdfNpy(dir.file("udf4.npy"));
  EXPECT_EQ(read.resolution, 3);
  EXPECT_EQ(read.channels, 4);
  EXPECT_EQ(read.at(2, 1, 0, 3), 210.75f);  // [i][j][k][c] C order
  EXPECT_EQ(read.data, written.data);

  UdfGrid scalar(2, 1, 0.5f);
  writeGridNpy(dir.file("udf1.npy"), scalar);
  const UdfGrid read1 = readUdfNpy(dir.file("udf1.npy"));
  EXPECT_EQ(read1.channels, 1);
  EXPECT_EQ(read1.data, scalar.data);

  LabelGrid labels(2, 1, -1);
  labels.at(1, 0, 1) = 42;
  writeGridNpy(dir.file("labels.npy"), labels);
  EXPECT_EQ(readLabelGridNpy(dir.file("labels.npy")).data, labels.data);
  BoundaryMask mask(2, 1, 0);
  mask.at(0, 1, 1) = 1;
  writeGridNpy(dir.file("mask.npy"), mask);
  EXPECT_EQ(readBoundaryMaskNpy(dir.file("mask.npy")).data, mask.data);
}

TEST(IoUdfNpy, RejectsWrongShapesDtypesAndValues) {
  ScratchDir dir;
  auto udf = [](const std::string& path) { return [path] { readUdfNpy(path); }; };
  const std::vector<float> values(4 * 4 * 5 * 4, 0.5f);
  struct Case { const char* name; std::vector<size_t> shape; };
  for (const Case& c : {Case{"flat.npy", {4, 4}}, Case{"box.npy", {4, 4, 5}},
                        Case{"three.npy", {4, 4, 4, 3}}, Case{"tiny.npy", {1, 1, 1}},
                        Case{"five_d.npy", {2, 2, 2, 4, 1}}}) {
    writeNpy(dir.file(c.name), c.shape, values.data());
    expectError(udf(dir.file(c.name)), dir.file(c.name), "expected (R,R,R) or (R,R,R,4)");
  }
  const std::vector<int32_t> ints(8, 1);
  writeNpy(dir.file("int.npy"), {2, 2, 2}, ints.data());
  expectError(udf(dir.file("int.npy")), dir.file("int.npy"), "expected float32");

  std::vector<float> bad(8, 0.5f);
  bad[5] = std::nanf("");
  writeNpy(dir.file("nan.npy"), {2, 2, 2}, bad.data());
  expectError(udf(dir.file("nan.npy")), dir.file("nan.npy"), "NaN/Inf value at node (1,0,1)");
  bad[5] = -0.25f;
  writeNpy(dir.file("neg.npy"), {2, 2, 2}, bad.data());
  expectError(udf(dir.file("neg.npy")), dir.file("neg.npy"), "negative distance");

  writeNpy(dir.file("mask_shape.npy"), {2, 2, 2, 4}, std::vector<uint8_t>(32).data());
  expectError([&] { readBoundaryMaskNpy(dir.file("mask_shape.npy")); }, dir.file("mask_shape.npy"),
              "expected (R,R,R)");
}

}  // namespace
}  // namespace nvd::io
