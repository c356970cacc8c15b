// Weight file: round trip, the paper's parameter count, and one distinct error per corruption.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.h"
#include "net/weights.h"

using namespace nvd::net;

namespace {

// Header field offsets, as documented in weights/FORMAT.md.
constexpr size_t kVersionOffset = 8, kBaseWidthOffset = 16, kDepthOffset = 20, kDataOffsetOffset = 40,
                 kDataSizeOffset = 48, kChecksumOffset = 56;

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("nvd_test_net_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void writeBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}
template <class T>
T field(const std::vector<char>& bytes, size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}
template <class T>
void setField(std::vector<char>& bytes, size_t offset, T v) {
  std::memcpy(bytes.data() + offset, &v, sizeof(T));
}

UNetArchitecture tiny() {
  UNetArchitecture a;
  a.base_width = 2;
  return a;
}

// Reads `path` expecting an nvd::Error; returns its message.
std::string readError(const std::string& path, const UNetArchitecture* expected = nullptr) {
  try {
    if (expected)
      readUNetWeights(path, *expected);
    else
      readUNetWeights(path);
  } catch (const nvd::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error reading " << path;
  return "";
}

class WeightFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path = tempPath(::testing::UnitTest::GetInstance()->current_test_info()->name());
    writeUNetWeights(path, randomUNetWeights(tiny(), 11));
    bytes = readBytes(path);
  }
  void TearDown() override { std::filesystem::remove(path); }
  std::string corrupt(const std::vector<char>& b) {
    writeBytes(path, b);
    return readError(path);
  }
  std::string path;
  std::vector<char> bytes;
};

}  // namespace

TEST(NetWeights, PaperArchitectureHasTheAuthorsParameterCount) {
  // 6,467,409 trainable parameters, counted by hand from the authors' layers
  // (docs: nvdnet-reference.md §1); 4 tensors + 4 BN per residual conv.
  EXPECT_EQ(trainableParameterCount(paperArchitecture()), 6467409);
  EXPECT_EQ(expectedTensors(paperArchitecture()).size(), size_t(4 * 12 + 4 * 2 + 4 * 12 + 6 + 2));
}

TEST(NetWeights, RoundTripIsExact) {
  const std::string path = tempPath("roundtrip");
  const UNetWeights written = randomUNetWeights(tiny(), 5);
  writeUNetWeights(path, written);
  const UNetWeights read = readUNetWeights(path, tiny());
  std::filesystem::remove(path);
  EXPECT_EQ(read.architecture, written.architecture);
  ASSERT_EQ(read.tensors.size(), written.tensors.size());
  for (size_t i = 0; i < read.tensors.size(); ++i) {
    EXPECT_EQ(read.tensors[i].name, written.tensors[i].name);
    EXPECT_EQ(read.tensors[i].shape, written.tensors[i].shape);
    EXPECT_EQ(read.tensors[i].values, written.tensors[i].values);
  }
  EXPECT_EQ(read.get("conv.0.conv1.0.weight").shape, (std::vector<int64_t>{4, 2, 3, 3, 3}));
  EXPECT_EQ(read.get("up.3.up.1.weight").shape, (std::vector<int64_t>{16, 32, 3, 3, 3}));
}

TEST(NetWeights, RandomInitIsDeterministicPerSeed) {
  EXPECT_EQ(randomUNetWeights(tiny(), 9).tensors[0].values, randomUNetWeights(tiny(), 9).tensors[0].values);
  EXPECT_NE(randomUNetWeights(tiny(), 9).tensors[0].values, randomUNetWeights(tiny(), 10).tensors[0].values);
}

TEST_F(WeightFile, EachCorruptionHasItsOwnError) {
  std::vector<std::string> messages;

  std::vector<char> b = bytes;
  b[0] ^= 0x20;
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("bad magic"), std::string::npos) << messages.back();

  b = bytes;
  setField<uint32_t>(b, kVersionOffset, 2);
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("unsupported format version 2"), std::string::npos) << messages.back();

  b = bytes;  // header architecture disagrees with the tensor table
  setField<uint32_t>(b, kBaseWidthOffset, 3);
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("has shape"), std::string::npos) << messages.back();

  b = bytes;  // architecture field out of range
  setField<uint32_t>(b, kDepthOffset, 0);
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("unsupported network architecture"), std::string::npos) << messages.back();

  b = bytes;  // truncated data
  b.resize(b.size() - 4);
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("size mismatch"), std::string::npos) << messages.back();

  b = bytes;  // truncated inside the header
  b.resize(20);
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("truncated"), std::string::npos) << messages.back();

  b = bytes;  // one data bit flipped
  b[b.size() - 3] ^= 0x01;
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("checksum mismatch"), std::string::npos) << messages.back();

  b = bytes;  // a NaN with a correct checksum: only the finiteness check can catch it
  const uint64_t data_offset = field<uint64_t>(b, kDataOffsetOffset);
  const uint64_t data_size = field<uint64_t>(b, kDataSizeOffset);
  setField<float>(b, size_t(data_offset) + 8, std::nanf(""));
  setField<uint64_t>(b, kChecksumOffset, fnv1a64(b.data() + data_offset, size_t(data_size)));
  messages.push_back(corrupt(b));
  EXPECT_NE(messages.back().find("non-finite value in tensor conv.0.conv1.0.weight at element 2"), std::string::npos)
      << messages.back();

  // Valid file, but not the architecture the caller needs.
  writeBytes(path, bytes);
  UNetArchitecture wider = tiny();
  wider.base_width = 4;
  messages.push_back(readError(path, &wider));
  EXPECT_NE(messages.back().find("architecture mismatch: file has in=4 base=2 depth=4 out=1, expected in=4 base=4"),
            std::string::npos)
      << messages.back();

  for (const std::string& m : messages) {
    EXPECT_NE(m.find(path), std::string::npos) << "message does not name the file: " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "message is not one line: " << m;
  }
  EXPECT_EQ(std::set<std::string>(messages.begin(), messages.end()).size(), messages.size());
}

TEST_F(WeightFile, MissingFileIsAnError) {
  EXPECT_NE(readError(path + ".absent").find("cannot open"), std::string::npos);
}
