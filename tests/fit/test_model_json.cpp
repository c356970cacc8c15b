// model.json read back through the reader beside its writer: what `nvd batch` reports of a
// finished result is what reconstruct wrote.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fit/output/model_json.h"

namespace nvd::fit {
namespace {

namespace fs = std::filesystem;

class ModelJsonFile : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove(path_); }
  std::string write(const nlohmann::json& j) {
    std::ofstream(path_) << j.dump(1);
    return path_.string();
  }
  fs::path path_ = fs::temp_directory_path() / ("nvd-model-json-" + std::to_string(::getpid()) + ".json");
};

Reconstruction twoSurfacesOneCurve() {
  Reconstruction r;
  r.surfaces.resize(2);
  r.curves.resize(1);
  r.curves[0].surfaces = {0, 1};
  r.ff = {{0, 1}};
  return r;
}

TEST_F(ModelJsonFile, AFinishedModelReadsBackItsInputCountsAndSolid) {
  ReconstructionInfo info;
  info.input = "/data/part.ply";
  info.frame.scale = 2;  // volumes come back in user units
  SolidResult solid;
  solid.valid = true;
  solid.volume = 8;
  const auto m = readFinishedModel(write(reconstructionJson(twoSurfacesOneCurve(), info, &solid)));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->input, "/data/part.ply");
  EXPECT_EQ(m->surfaces, 2u);
  EXPECT_EQ(m->curves, 1u);
  EXPECT_EQ(m->vertices, 0u);
  ASSERT_TRUE(m->solid_valid);
  EXPECT_TRUE(*m->solid_valid);
  ASSERT_TRUE(m->volume);
  EXPECT_DOUBLE_EQ(*m->volume, 1.0);
}

TEST_F(ModelJsonFile, WithoutASolidThereIsNoSolidSummary) {
  const auto m = readFinishedModel(write(reconstructionJson(twoSurfacesOneCurve(), ReconstructionInfo())));
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->solid_valid);
  EXPECT_FALSE(m->volume);
}

TEST_F(ModelJsonFile, UnfinishedMissingOrMalformedIsNotDone) {
  nlohmann::json j = reconstructionJson(twoSurfacesOneCurve(), ReconstructionInfo());
  j.erase("finished");
  EXPECT_FALSE(readFinishedModel(write(j)));
  j["finished"] = true;
  j.erase("counts");
  EXPECT_FALSE(readFinishedModel(write(j)));
  std::ofstream(path_) << "{\"finished\": tr";
  EXPECT_FALSE(readFinishedModel(path_.string()));
  EXPECT_FALSE(readFinishedModel((path_.string() + ".absent")));
}

}  // namespace
}  // namespace nvd::fit
