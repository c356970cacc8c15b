// fit/brep/shape_job_in_child.h: a job's shape comes back; a unit that runs past its limit, a
// job past the total limit, an exception and a job without a result are each reported, with
// the units finished before.
#include <BRepPrimAPI_MakeBox.hxx>
#include <gtest/gtest.h>
#include <unistd.h>

#include <stdexcept>

#include "fit/brep/shape_job_in_child.h"
#include "fit/brep/shape_measures.h"

namespace nvd::fit {
namespace {

TEST(ShapeJobInChild, ShapeAndUnitsComeBack) {
  const ShapeJobResult r = runShapeJobInChild(
      [](const std::function<void(char)>& unit_done) -> std::optional<TopoDS_Shape> {
        unit_done('a');
        unit_done('b');
        return BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape();
      },
      5.0, 20.0);
  ASSERT_TRUE(r.shape) << r.why;
  EXPECT_EQ(countOf(*r.shape, TopAbs_FACE), 6);
  EXPECT_EQ(r.units, "ab");
  EXPECT_FALSE(r.timed_out);
}

TEST(ShapeJobInChild, StalledUnitIsKilled) {
  const ShapeJobResult r = runShapeJobInChild(
      [](const std::function<void(char)>& unit_done) -> std::optional<TopoDS_Shape> {
        unit_done('a');
        sleep(30);
        return BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape();
      },
      0.3, 20.0);
  EXPECT_FALSE(r.shape);
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.units, "a");
  EXPECT_NE(r.why.find("a step within 0.3 s"), std::string::npos) << r.why;
}

TEST(ShapeJobInChild, TotalLimitHoldsWhileUnitsProgress) {
  const ShapeJobResult r = runShapeJobInChild(
      [](const std::function<void(char)>& unit_done) -> std::optional<TopoDS_Shape> {
        for (;;) {
          usleep(20000);
          unit_done('u');
        }
      },
      1.0, 0.5);
  EXPECT_FALSE(r.shape);
  EXPECT_TRUE(r.timed_out);
  EXPECT_GT(r.units.size(), 3u);
  EXPECT_NE(r.why.find("within 0.5 s"), std::string::npos) << r.why;
}

TEST(ShapeJobInChild, ExceptionAndNoResultAreReported) {
  const ShapeJobResult raised = runShapeJobInChild(
      [](const std::function<void(char)>&) -> std::optional<TopoDS_Shape> { throw std::runtime_error("no"); }, 5.0,
      5.0);
  EXPECT_FALSE(raised.shape);
  EXPECT_FALSE(raised.timed_out);
  EXPECT_EQ(raised.why, "raised an exception");
  const ShapeJobResult none = runShapeJobInChild(
      [](const std::function<void(char)>&) -> std::optional<TopoDS_Shape> { return std::nullopt; }, 5.0, 5.0);
  EXPECT_FALSE(none.shape);
  EXPECT_EQ(none.why, "could not write its result");
}

}  // namespace
}  // namespace nvd::fit
