// Layout parsing, grouping and re-indexing (no files).
#include <gtest/gtest.h>

#include "core/error.h"
#include "eval/evaluation_layout.h"

namespace nvd::eval {
namespace {

TEST(EvalLayout, ParsesAdjacency) {
  const Adjacency a = parseAdjacencyMatrix("FE\n0 1 2\n1 2\r\n2\n\nEV\n1 0 3\n2\n", "t");
  EXPECT_EQ(a.fe, (IndexPairs{{0, 1}, {0, 2}, {1, 2}}));
  EXPECT_EQ(a.ev, (IndexPairs{{1, 0}, {1, 3}}));
}

TEST(EvalLayout, FormatRoundTrips) {
  EvaluationLayout layout;
  layout.surfaces.resize(3);
  layout.curves.resize(2);
  layout.fe = {{0, 1}, {2, 0}, {2, 1}};
  layout.ev = {{1, 4}};
  const std::string text = formatAdjacencyMatrix(layout);
  EXPECT_EQ(text, "FE\n0 1\n1\n2 0 1\nEV\n0\n1 4\n");
  const Adjacency a = parseAdjacencyMatrix(text, "t");
  EXPECT_EQ(a.fe, layout.fe);
  EXPECT_EQ(a.ev, layout.ev);
}

TEST(EvalLayout, RejectsMalformedAdjacency) {
  for (const char* bad : {"", "0 1\nEV\n", "FE\n0 1\n", "FE\n0 x\nEV\n", "FE\n0 -1\nEV\n", "EV\nFE\n",
                          "FE\n0 1.5\nEV\n", "FE\nFE\nEV\n", "FE\n99999999999 1\nEV\n"}) {
    try {
      parseAdjacencyMatrix(bad, "adj_matrix.txt");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos);
      EXPECT_EQ(message.rfind("adj_matrix.txt", 0), 0u) << message;
    }
  }
}

TEST(EvalLayout, GroupsByPrimitiveIndex) {
  const std::vector<Vec3f> points = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(2, 0, 0)};
  const std::vector<int> ids = {2, 0, 2};
  const PointGroups groups = groupByPrimitiveIndex(points, &ids, "c.ply");
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].size(), 1u);
  EXPECT_TRUE(groups[1].empty());
  EXPECT_EQ(groups[2].size(), 2u);
  const std::vector<int> negative = {0, -1, 0}, short_ids = {0};
  EXPECT_THROW(groupByPrimitiveIndex(points, &negative, "c.ply"), Error);
  EXPECT_THROW(groupByPrimitiveIndex(points, &short_ids, "c.ply"), Error);
  EXPECT_THROW(groupByPrimitiveIndex(points, nullptr, "c.ply"), Error);
  EXPECT_TRUE(groupByPrimitiveIndex({}, nullptr, "c.ply").empty());
}

TEST(EvalLayout, RemovesEmptyPrimitivesAndReindexes) {
  EvaluationLayout layout;
  layout.vertices = {Vec3f::Zero(), Vec3f::Ones()};
  layout.curves = {{Vec3f::Zero()}, {}, {Vec3f::Ones()}};
  layout.surfaces = {{}, {Vec3f::Zero()}, {Vec3f::Ones()}};
  layout.fe = {{0, 0}, {1, 1}, {1, 2}, {2, 0}, {7, 0}};
  layout.ev = {{0, 0}, {1, 1}, {2, 1}, {2, 9}};
  const EvaluationLayout out = removeEmptyPrimitives(layout);
  EXPECT_EQ(out.curves.size(), 2u);
  EXPECT_EQ(out.surfaces.size(), 2u);
  EXPECT_EQ(out.fe, (IndexPairs{{0, 1}, {1, 0}}));  // (1,2)->(0,1), (2,0)->(1,0)
  EXPECT_EQ(out.ev, (IndexPairs{{0, 0}, {1, 1}}));  // (2,1)->(1,1)
}

}  // namespace
}  // namespace nvd::eval
