// fit/brep/step_round_trip: a shape read back from in-memory STEP. The fixture is the merged solid
// of synthetic test part 110020's inside cells (ground-truth boundary, R = 256), as the
// arrangement left it: BRepCheck_Analyzer rejects it, and it checks valid, with the same
// volume, once read back from STEP (which is how build_solid repairs it).
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <gtest/gtest.h>

#include <filesystem>

#include "fit/brep/build_solid.h"
#include "fit/brep/step_round_trip.h"

namespace nvd::fit {
namespace {

TEST(StepRoundTrip, BoxComesBackTheSame) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(2, 3, 4).Shape();
  const std::optional<TopoDS_Shape> back = stepRoundTrip(box);
  ASSERT_TRUE(back);
  const SolidCheck c = checkSolid(*back);
  EXPECT_TRUE(c.valid) << c.problem;
  EXPECT_EQ(c.faces, 6);
  EXPECT_NEAR(c.volume, 24.0, 1e-9);
}

TEST(StepRoundTrip, MergedCellsTheCheckerRejectsAreValidAfterIt) {
  const std::string path = "tests/fit/data/merged-cells-110020.brep";
  // The fixture is part of the repository: a missing one is a failure, not a skip.
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " not found (ctest runs from the repository root)";
  TopoDS_Shape merged;
  BRep_Builder builder;
  ASSERT_TRUE(BRepTools::Read(merged, path.c_str(), builder));
  const SolidCheck before = checkSolid(merged);
  EXPECT_FALSE(before.valid);
  ASSERT_GT(before.volume, 0);
  const std::optional<TopoDS_Shape> back = stepRoundTrip(merged);
  ASSERT_TRUE(back);
  const SolidCheck after = checkSolid(*back);
  EXPECT_TRUE(after.valid) << after.problem;
  EXPECT_EQ(after.faces, before.faces);
  EXPECT_NEAR(after.volume / before.volume, 1.0, 1e-3);
}

}  // namespace
}  // namespace nvd::fit
