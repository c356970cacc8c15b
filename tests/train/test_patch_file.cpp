#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "train/patch_file.h"

namespace nvd::train {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("nvd_patch_" + std::to_string(::getpid()) + "_" + name)).string();
}

PatchFile samplePatches() {
  PatchFile file;
  file.resolution = 64;
  file.seed = 1234;
  file.noise = 0.01f;
  file.band = 0.07f;
  for (int n = 0; n < 2; ++n) {
    TrainingPatch p;
    p.origin = {n * 16, 8, 32};
    p.features.resize(size_t(kFeatureChannels) * kPatchVoxelCount);
    p.boundary.resize(kPatchVoxelCount);
    p.analytic.resize(kPatchVoxelCount);
    for (size_t v = 0; v < p.features.size(); ++v) p.features[v] = float(std::sin(0.37 * double(v) + n)) * 0.3f;
    for (size_t v = 0; v < p.boundary.size(); ++v) {
      p.boundary[v] = uint8_t((v * 7 + n) % 3 == 0);
      p.analytic[v] = uint8_t((v * 5 + n) % 4 == 1);
    }
    file.patches.push_back(p);
  }
  return file;
}

TEST(HalfFloat, RoundTripsAndRoundsToNearestEven) {
  EXPECT_EQ(floatToHalf(1.0f), 0x3c00);
  EXPECT_EQ(floatToHalf(-2.0f), 0xc000);
  EXPECT_EQ(floatToHalf(65504.f), 0x7bff);
  EXPECT_EQ(floatToHalf(70000.f), 0x7c00);
  EXPECT_EQ(floatToHalf(0.f), 0x0000);
  EXPECT_EQ(floatToHalf(std::ldexp(1.f, -24)), 0x0001);  // smallest subnormal
  EXPECT_EQ(floatToHalf(std::ldexp(1.f, -25)), 0x0000);  // halfway to zero: ties to even
  EXPECT_EQ(floatToHalf(1.0f + std::ldexp(1.f, -11)), 0x3c00);      // halfway, even below
  EXPECT_EQ(floatToHalf(1.0f + 3 * std::ldexp(1.f, -11)), 0x3c02);  // halfway, even above
  EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(std::numeric_limits<float>::quiet_NaN()))));
  for (uint32_t h = 0; h < 0x7c00; ++h) EXPECT_EQ(floatToHalf(halfToFloat(uint16_t(h))), h) << h;
  for (float x : {0.0078f, 0.07f, -0.577f, 0.999f, 1e-4f}) EXPECT_NEAR(halfToFloat(floatToHalf(x)), x, 5e-4f * std::abs(x));
}

TEST(PatchFile, WritesAndReadsBack) {
  const PatchFile file = samplePatches();
  const std::string path = tempPath("ok.nvdp");
  writePatchFile(path, file);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const PatchFile back = readPatchFile(path);
  EXPECT_EQ(back.resolution, 64);
  EXPECT_EQ(back.seed, 1234u);
  EXPECT_FLOAT_EQ(back.noise, 0.01f);
  ASSERT_EQ(back.patches.size(), 2u);
  for (size_t n = 0; n < 2; ++n) {
    EXPECT_EQ(back.patches[n].origin, file.patches[n].origin);
    EXPECT_EQ(back.patches[n].boundary, file.patches[n].boundary);
    EXPECT_EQ(back.patches[n].analytic, file.patches[n].analytic);
    for (size_t v = 0; v < file.patches[n].features.size(); ++v)
      ASSERT_NEAR(back.patches[n].features[v], file.patches[n].features[v], 2e-4f);
  }
  std::filesystem::remove(path);
}

TEST(PatchFile, RejectsDamagedFiles) {
  const std::string path = tempPath("bad.nvdp");
  writePatchFile(path, samplePatches());
  const auto size = std::filesystem::file_size(path);
  auto expectError = [&](const std::string& what) {
    try {
      readPatchFile(path);
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  std::filesystem::resize_file(path, size - 100);
  expectError("size mismatch");
  std::filesystem::resize_file(path, 20);
  expectError("truncated");
  writePatchFile(path, samplePatches());
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put(char(0x55));
  }
  expectError("checksum mismatch");
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(0);
    f.put('X');
  }
  expectError("bad magic");
  std::filesystem::remove(path);
  try {
    readPatchFile(path);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace nvd::train
