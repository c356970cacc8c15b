// fit/brep/unify_faces.h: two boxes fused side by side have their top, bottom, front and back
// faces split in two (10 faces); unifying gives the 6 faces of one box with the same volume,
// both directly and through the STEP round trip, and the round trip prints nothing.
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <gtest/gtest.h>

#include "fit/brep/shape_measures.h"
#include "fit/brep/unify_faces.h"

namespace nvd::fit {
namespace {

TopoDS_Shape twoBoxes() {
  const TopoDS_Shape a = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(0.5, 0.4, 0.3)).Shape();
  const TopoDS_Shape b = BRepPrimAPI_MakeBox(gp_Pnt(0.5, 0, 0), gp_Pnt(1.0, 0.4, 0.3)).Shape();
  return BRepAlgoAPI_Fuse(a, b).Shape();
}

TEST(UnifyFaces, SplitFacesOfOneBoxBecomeSix) {
  const TopoDS_Shape split = twoBoxes();
  ASSERT_EQ(countOf(split, TopAbs_FACE), 10);
  for (const bool via_step : {false, true}) {
    std::string why;
    testing::internal::CaptureStdout();
    const auto unified = unifyFacesWithTimeLimit(split, 30.0, why, via_step);
    const std::string printed = testing::internal::GetCapturedStdout();
    ASSERT_TRUE(unified) << why;
    EXPECT_EQ(countOf(*unified, TopAbs_FACE), 6) << "via_step " << via_step;
    EXPECT_TRUE(BRepCheck_Analyzer(*unified).IsValid());
    EXPECT_NEAR(volumeOf(*unified), 0.12, 1e-9);
    EXPECT_EQ(printed, "");
  }
}

}  // namespace
}  // namespace nvd::fit
