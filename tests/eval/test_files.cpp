// Round trips through files on disk (needs io/ply), the authors' <id>/eval/ form, folder mode.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "eval/evaluate_directories.h"
#include "eval/hungarian.h"
#include "eval/primitive_matching.h"
#include "io/ply.h"
#include "synthetic_shapes.h"

namespace fs = std::filesystem;

namespace nvd::eval {
namespace {

class EvalFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("nvd_eval_test_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string path(const std::string& relative) const { return (root_ / relative).string(); }
  fs::path root_;
};

TEST_F(EvalFiles, RoundTripKeepsEverything) {
  const EvaluationLayout gt = testing::separatedPatches();
  writeEvaluationLayout(path("gt"), gt);
  const EvaluationLayout back = readEvaluationLayout(path("gt"));
  ASSERT_EQ(back.surfaces.size(), gt.surfaces.size());
  ASSERT_EQ(back.curves.size(), gt.curves.size());
  EXPECT_EQ(back.vertices, gt.vertices);
  for (size_t s = 0; s < gt.surfaces.size(); ++s) EXPECT_EQ(back.surfaces[s], gt.surfaces[s]);
  for (size_t c = 0; c < gt.curves.size(); ++c) EXPECT_EQ(back.curves[c], gt.curves[c]);
  EXPECT_EQ(back.fe, gt.fe);
  EXPECT_EQ(back.ev, gt.ev);

  // The authors' layout: <id>/eval/..., scored against the files on disk.
  EvaluationLayout pred = gt;
  for (Vec3f& p : pred.surfaces[1]) p.z() += 0.015f;
  writeEvaluationLayout(path("pred/eval"), pred);
  const DirectoryEvaluation result = evaluateDirectories(path("pred"), path("gt"));
  ASSERT_TRUE(result.single_shape);
  const ShapeMetrics& m = result.shapes.at(0).metrics;
  EXPECT_NEAR(*m.surfaces.chamfer, 0.0075, 1e-6);
  EXPECT_NEAR(*m.surfaces.precision, 0.9, 1e-6);
  EXPECT_NEAR(*m.curves.f1, 1.0, 1e-6);
}

TEST_F(EvalFiles, EmptyCategoriesRoundTrip) {
  EvaluationLayout gt = testing::separatedPatches();
  gt.vertices.clear();
  gt.ev.clear();
  writeEvaluationLayout(path("novertices"), gt);
  writeEvaluationLayout(path("nothing"), EvaluationLayout{});
  const EvaluationLayout back = readEvaluationLayout(path("novertices"));
  EXPECT_TRUE(back.vertices.empty());
  EXPECT_TRUE(back.ev.empty());
  const ShapeMetrics m = evaluateShape(readEvaluationLayout(path("nothing")), back);
  EXPECT_FALSE(m.vertices.f1);
  EXPECT_EQ(*m.surfaces.f1, 0.0);
}

TEST_F(EvalFiles, FolderModeScoresMissingPredictionAsEmpty) {
  const EvaluationLayout gt = testing::separatedPatches();
  writeEvaluationLayout(path("gt/a"), gt);
  writeEvaluationLayout(path("gt/b"), gt);
  writeEvaluationLayout(path("pred/a/eval"), gt);
  fs::create_directories(path("pred/b/mesh"));  // extraction ran but wrote no eval layout
  const DirectoryEvaluation result = evaluateDirectories(path("pred"), path("gt"));
  ASSERT_FALSE(result.single_shape);
  ASSERT_EQ(result.shapes.size(), 2u);
  EXPECT_EQ(result.shapes[0].name, "a");
  EXPECT_NEAR(*result.shapes[0].metrics.surfaces.f1, 1.0, 1e-6);
  EXPECT_EQ(*result.shapes[1].metrics.surfaces.f1, 0.0);
  EXPECT_EQ(*result.shapes[1].metrics.surfaces.chamfer, 1.0);
  ASSERT_EQ(result.notes.size(), 1u);
  const std::string json = folderJson(result.shapes);
  EXPECT_NE(json.find("\"shape_count\": 2"), std::string::npos);
  const std::string table = folderTable(result.shapes);
  EXPECT_NE(table.find("mean"), std::string::npos);
}

TEST_F(EvalFiles, BadInputIsOneLineError) {
  auto expectError = [](auto&& call, const std::string& fragment) {
    try {
      call();
      ADD_FAILURE() << "no error, expected: " << fragment;
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  };
  expectError([&] { readEvaluationLayout(path("nowhere")); }, "no such directory");
  fs::create_directories(path("empty"));
  expectError([&] { readEvaluationLayout(path("empty")); }, "no evaluation layout");

  const EvaluationLayout gt = testing::separatedPatches();
  writeEvaluationLayout(path("partial"), gt);
  fs::remove(path("partial/curves.ply"));
  expectError([&] { readEvaluationLayout(path("partial")); }, "curves.ply: missing");

  writeEvaluationLayout(path("badadj"), gt);
  std::ofstream(path("badadj/adj_matrix.txt")) << "FE\n0 zero\nEV\n";
  expectError([&] { readEvaluationLayout(path("badadj")); }, "adj_matrix.txt:2");

  writeEvaluationLayout(path("noindex"), gt);
  io::PlyPoints plain;
  plain.points = gt.surfaces[0];
  io::writePlyPoints(path("noindex/surfaces.ply"), plain);
  expectError([&] { readEvaluationLayout(path("noindex")); }, "primitive_index");

  writeEvaluationLayout(path("negative"), gt);
  io::PlyPoints negative;
  negative.points = gt.surfaces[0];
  negative.int_props["primitive_index"].assign(negative.points.size(), 0);
  negative.int_props["primitive_index"][5] = -2;
  io::writePlyPoints(path("negative/surfaces.ply"), negative);
  expectError([&] { readEvaluationLayout(path("negative")); }, "negative");

  writeEvaluationLayout(path("nan"), gt);
  io::PlyPoints with_nan;
  with_nan.points = gt.vertices;
  with_nan.points[1].y() = std::numeric_limits<float>::quiet_NaN();
  io::writePlyPoints(path("nan/vertices.ply"), with_nan);
  expectError([&] { readEvaluationLayout(path("nan")); }, "vertices.ply: point 1 has a non-finite coordinate");
}

}  // namespace
}  // namespace nvd::eval

namespace nvd::eval {
namespace {

// Timing, not a check: run with --gtest_also_run_disabled_tests. Writes a large GT/prediction
// pair to $NVD_EVAL_TIMING_DIR (default /tmp/nvd_eval_timing) for timing `nvd eval` too.
TEST(EvalTiming, DISABLED_LargeShape) {
  const char* env = std::getenv("NVD_EVAL_TIMING_DIR");
  const std::string dir = env ? env : "/tmp/nvd_eval_timing";
  const EvaluationLayout gt = testing::subdividedCube(6, 30000, 1);
  EvaluationLayout pred = testing::permuted(testing::subdividedCube(6, 30000, 2), 5);
  for (Vec3f& p : pred.surfaces[0]) p.x() += 0.02f;
  writeEvaluationLayout(dir + "/gt", gt);
  writeEvaluationLayout(dir + "/pred", pred);
  const auto start = std::chrono::steady_clock::now();
  const ShapeMetrics m = evaluateShape(pred, gt);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("surfaces %zu (%zu pts) vs %zu (%zu pts), curves %zu, vertices %zu: evaluateShape %.2f s\n",
              pred.surfaces.size(), pointCount(pred.surfaces), gt.surfaces.size(), pointCount(gt.surfaces),
              gt.curves.size(), gt.vertices.size(), seconds);
  std::printf("%s\n", shapeTable(m).c_str());

  // The lazy matching against the full exact cost matrix on the same surfaces.
  auto t0 = std::chrono::steady_clock::now();
  const PrimitiveMatching lazy = matchPrimitives(removeEmptyPrimitives(pred).surfaces, gt.surfaces);
  auto t1 = std::chrono::steady_clock::now();
  const auto full = primitiveCostMatrix(removeEmptyPrimitives(pred).surfaces, gt.surfaces);
  const std::vector<int> best = solveAssignment(full);
  auto t2 = std::chrono::steady_clock::now();
  double lazy_total = 0, full_total = 0;
  for (size_t i = 0; i < best.size(); ++i) {
    if (best[i] >= 0) full_total += full[i][best[i]];
    if (lazy.match[i] >= 0) lazy_total += full[i][lazy.match[i]];
  }
  std::printf("surface matching: lazy %.2f s (%zu of %zu pair costs, %d solves), full matrix %.2f s; totals %.9f vs %.9f\n",
              std::chrono::duration<double>(t1 - t0).count(), lazy.exact_pairs, full.size() * full[0].size(),
              lazy.rounds, std::chrono::duration<double>(t2 - t1).count(), lazy_total, full_total);

  // A coarser prediction (each predicted patch covers four GT patches) and a shifted one.
  EvaluationLayout shifted = pred;
  for (auto& surface : shifted.surfaces)
    for (Vec3f& p : surface) p += Vec3f(0.03f, 0.02f, 0.01f);
  for (const auto& [label, other] : {std::make_pair("coarse 3x3 prediction", testing::subdividedCube(3, 30000, 3)),
                                     std::make_pair("prediction shifted by 0.037", shifted)}) {
    const auto s0 = std::chrono::steady_clock::now();
    const ShapeMetrics mo = evaluateShape(other, gt);
    std::printf("%s: evaluateShape %.2f s, f1_s %.4f, cd_s %.4f\n", label,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count(), *mo.surfaces.f1,
                *mo.surfaces.chamfer);
  }
}

}  // namespace
}  // namespace nvd::eval
