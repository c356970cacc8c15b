// Training packs (train/patch_pack.h): a part survives the record exactly, a stopped writer's
// torn tail is cut and the pack appended to, a damaged record is an error naming the file, and
// an unpacked part's features are those of the UDF of its points.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "train/patch_pack.h"

namespace nvd::train {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("nvd_pack_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Points on a sphere of radius 0.5 and two patches on its surface, flags a fixed pattern.
PackedPart samplePart(uint64_t seed) {
  PackedPart part;
  part.seed = seed;
  part.resolution = 64;
  part.noise = 0.005f;
  for (int n = 0; n < 2000; ++n) {
    const double z = 1.0 - 2.0 * (n + 0.5) / 2000.0, r = std::sqrt(1.0 - z * z), a = 2.399963 * n;
    part.points.push_back(Vec3f(float(0.5 * r * std::cos(a)), float(0.5 * r * std::sin(a)), float(0.5 * z)));
  }
  part.origins = {{32, 16, 16}, {16, 16, 0}};
  for (size_t p = 0; p < part.origins.size(); ++p) {
    std::vector<uint8_t> flags(kPatchVoxelCount);
    for (size_t v = 0; v < flags.size(); ++v) flags[v] = uint8_t((v * 7 + p) % 5 == 0);
    part.boundary.push_back(flags);
  }
  part.feature_checksum = 42;
  return part;
}

TEST(PatchPack, RecordRoundTripsExactly) {
  const PackedPart part = samplePart(7);
  const PackedPart back = decodePackRecord(PackWriter::encode(part), "test");
  EXPECT_EQ(back.seed, part.seed);
  EXPECT_FALSE(back.validation);
  EXPECT_EQ(back.resolution, part.resolution);
  EXPECT_EQ(back.noise, part.noise);
  EXPECT_EQ(back.band, part.band);
  EXPECT_EQ(back.feature_checksum, part.feature_checksum);
  ASSERT_EQ(back.points.size(), part.points.size());
  for (size_t n = 0; n < part.points.size(); ++n) EXPECT_EQ(back.points[n], part.points[n]);
  EXPECT_EQ(back.origins, part.origins);
  EXPECT_EQ(back.boundary, part.boundary);
}

TEST(PatchPack, WriterCutsATornTailAndAppends) {
  const std::string path = tempPath("torn.nvdz");
  std::filesystem::remove(path);
  PackedPart val = samplePart(100000);
  val.validation = true;
  {
    PackWriter writer(path);
    writer.append(PackWriter::encode(samplePart(1)), samplePart(1));
    writer.append(PackWriter::encode(val), val);
  }
  const auto complete = std::filesystem::file_size(path);
  {
    const std::vector<uint8_t> record = PackWriter::encode(samplePart(2));
    std::ofstream out(path, std::ios::binary | std::ios::app);
    out.write(reinterpret_cast<const char*>(record.data()), std::streamsize(record.size() / 2));  // a stopped writer
  }
  EXPECT_THROW(readPackRecords(path), Error);
  PackWriter writer(path);
  EXPECT_EQ(std::filesystem::file_size(path), complete);
  EXPECT_EQ(writer.seeds(false), std::vector<uint64_t>{1});
  EXPECT_EQ(writer.seeds(true), std::vector<uint64_t>{100000});
  writer.append(PackWriter::encode(samplePart(2)), samplePart(2));
  const auto records = readPackRecords(path);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(decodePackRecord(records[2], path).seed, 2u);
  std::filesystem::remove(path);
}

TEST(PatchPack, DamagedRecordIsAnErrorNamingTheFile) {
  const std::string path = tempPath("damaged.nvdz");
  std::filesystem::remove(path);
  PackWriter(path).append(PackWriter::encode(samplePart(1)), samplePart(1));
  {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekp(100);
    file.put('\x5a');
  }
  try {
    readPackRecords(path);
    FAIL() << "a damaged record was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(PatchPack, UnpackedPatchesHoldTheUdfOfThePoints) {
  const PackedPart part = samplePart(3);
  const PatchFile file = unpackPart(part);
  ASSERT_EQ(file.patches.size(), 2u);
  EXPECT_EQ(file.seed, 3u);
  EXPECT_EQ(file.patches[0].boundary, part.boundary[0]);
  // Patch 1 starts at node (16, 16, 0): its voxel (16, 16, 0) is global node (32, 32, 0), near
  // x = y = 0, z = -1 in the canonical frame, about 0.5 from the sphere: far from the band, d is
  // the distance to the nearest point there.
  const double spacing = 2.0 / 63.0;
  const auto& features = file.patches[1].features;
  const int v = (16 * kPatchEdge + 16) * kPatchEdge + 0;
  const double x = -1.0 + 32 * spacing, y = x, z = -1.0;
  const double expected = std::sqrt(x * x + y * y + z * z) - 0.5;
  EXPECT_NEAR(features[size_t(v)], expected, 0.02);
  // The flags the network is scored on are the packed ones; the analytic ones are recomputed.
  EXPECT_EQ(file.patches[1].boundary, part.boundary[1]);
  EXPECT_EQ(file.patches[1].analytic.size(), size_t(kPatchVoxelCount));
}

}  // namespace
}  // namespace nvd::train
