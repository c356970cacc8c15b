// core/kd_tree.h against linear scans on random points, for every query, including ties
// (duplicated and lattice points) that must be broken by the lower original index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "core/kd_tree.h"

namespace nvd {
namespace {

using Hit = std::pair<float, int>;

std::vector<Vec3f> randomPoints(int n, std::mt19937& rng, float z_scale = 1.f) {
  std::uniform_real_distribution<float> coord(-1.f, 1.f);
  std::vector<Vec3f> points(n);
  for (auto& p : points) p = Vec3f(coord(rng), coord(rng), z_scale * coord(rng));
  return points;
}

// Integer lattice points, each twice: many exactly equal distances from lattice queries.
std::vector<Vec3f> latticeWithDuplicates() {
  std::vector<Vec3f> points;
  for (int copy = 0; copy < 2; ++copy)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        for (int k = 0; k < 5; ++k) points.emplace_back(float(i), float(j), float(k));
  return points;
}

// The k nearest by (squared distance, index), the squared distance computed as the tree does.
std::vector<Hit> bruteNearestK(const std::vector<Vec3f>& points, const Vec3f& q, int k, int exclude) {
  std::vector<Hit> all;
  for (int i = 0; i < int(points.size()); ++i)
    if (i != exclude) all.emplace_back((points[i] - q).squaredNorm(), i);
  std::sort(all.begin(), all.end());
  if (int(all.size()) > k) all.resize(std::max(k, 0));
  return all;
}

std::vector<int> bruteWithin(const std::vector<Vec3f>& points, const Vec3f& q, float radius) {
  std::vector<int> inside;
  for (int i = 0; i < int(points.size()); ++i)
    if ((points[i] - q).squaredNorm() <= radius * radius) inside.push_back(i);
  return inside;
}

std::vector<int> treeWithin(const KdTree& tree, const Vec3f& q, float radius) {
  std::vector<int> inside;
  tree.forEachWithin(q, radius, [&](int i) { inside.push_back(i); });
  std::sort(inside.begin(), inside.end());
  return inside;
}

double bruteNearestDistance(const std::vector<Vec3f>& points, const Vec3f& q) {
  double best = INFINITY;
  for (const auto& p : points) best = std::min(best, (p.cast<double>() - q.cast<double>()).norm());
  return best;
}

// Moved from tests/eval (the metrics' tree): flat-ish clouds like sampled patches.
TEST(CoreKdTree, NearestDistanceEqualsLinearScan) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> coord(-1.f, 1.f);
  for (int n : {1, 5, 13, 200, 3000}) {
    std::vector<Vec3f> points(n);
    for (auto& p : points) p = Vec3f(coord(rng), coord(rng), 0.1f * coord(rng));  // flat-ish, like patches
    const KdTree tree(points);
    for (int q = 0; q < 200; ++q) {
      const Vec3f query(2 * coord(rng), 2 * coord(rng), 2 * coord(rng));
      double best = INFINITY;
      for (const auto& p : points) best = std::min(best, (p.cast<double>() - query.cast<double>()).norm());
      EXPECT_DOUBLE_EQ(tree.nearestDistance(query), best);
    }
  }
  EXPECT_TRUE(std::isinf(KdTree(std::vector<Vec3f>{}).nearestDistance(Vec3f::Zero())));
}

TEST(CoreKdTree, NearestAndNearestKEqualLinearScan) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> coord(-1.5f, 1.5f);
  std::uniform_int_distribution<int> pick_k(1, 20);
  for (int n : {1, 2, 9, 13, 100, 2000}) {
    const std::vector<Vec3f> points = randomPoints(n, rng);
    const KdTree tree(points);
    ASSERT_EQ(tree.size(), size_t(n));
    for (int t = 0; t < 150; ++t) {
      // Half the queries sit on a stored point and exclude it, as the UDF's neighbour search does.
      const bool on_point = t % 2 == 1;
      const int exclude = on_point ? t % n : -1;
      const Vec3f q = on_point ? points[exclude] : Vec3f(coord(rng), coord(rng), coord(rng));
      const int k = pick_k(rng);
      EXPECT_EQ(tree.nearestK(q, k, exclude), bruteNearestK(points, q, k, exclude)) << "n=" << n << " k=" << k;
      const auto brute = bruteNearestK(points, q, 1, exclude);
      const Hit expected = brute.empty() ? Hit{0.f, -1} : brute[0];
      EXPECT_EQ(tree.nearest(q, exclude), expected) << "n=" << n;
    }
  }
}

TEST(CoreKdTree, TiesAreBrokenByLowerOriginalIndex) {
  const std::vector<Vec3f> points = latticeWithDuplicates();
  const KdTree tree(points);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> lattice(0, 8);
  for (int t = 0; t < 300; ++t) {
    // Half-integer queries are equidistant from up to 8 lattice points (16 with the copies).
    const Vec3f q(0.5f * lattice(rng), 0.5f * lattice(rng), 0.5f * lattice(rng));
    const int exclude = t % 3 == 0 ? t % int(points.size()) : -1;
    for (int k : {1, 2, 3, 7, 16, 17, 40})
      EXPECT_EQ(tree.nearestK(q, k, exclude), bruteNearestK(points, q, k, exclude));
    EXPECT_EQ(tree.nearest(q, exclude), bruteNearestK(points, q, 1, exclude)[0]);
  }
  // Two copies of every point: the nearest of a stored point is itself, then its copy.
  EXPECT_EQ(tree.nearest(points[130]), Hit(0.f, 5));
  EXPECT_EQ(tree.nearest(points[5], 5), Hit(0.f, 130));
}

TEST(CoreKdTree, ForEachWithinEqualsLinearScan) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> coord(-1.2f, 1.2f), radius(0.f, 0.6f);
  for (int n : {1, 7, 300, 2000}) {
    const std::vector<Vec3f> points = randomPoints(n, rng, 0.2f);
    const KdTree tree(points);
    for (int t = 0; t < 100; ++t) {
      const Vec3f q(coord(rng), coord(rng), coord(rng));
      const float r = radius(rng);
      EXPECT_EQ(treeWithin(tree, q, r), bruteWithin(points, q, r)) << "n=" << n << " r=" << r;
    }
  }
  // Lattice points exactly on the sphere |p - q| = radius are inside, each visited once.
  const std::vector<Vec3f> lattice = latticeWithDuplicates();
  const KdTree lattice_tree(lattice);
  for (float r : {0.f, 1.f, std::sqrt(2.f), 2.f, 10.f})
    EXPECT_EQ(treeWithin(lattice_tree, Vec3f(2, 2, 2), r), bruteWithin(lattice, Vec3f(2, 2, 2), r)) << r;
  EXPECT_EQ(treeWithin(lattice_tree, Vec3f(2, 2, 2), 10.f).size(), lattice.size());
  EXPECT_TRUE(treeWithin(lattice_tree, Vec3f(2, 2, 2), -1.f).empty());
}

TEST(CoreKdTree, MeanNearestDistanceEqualsLinearScan) {
  std::mt19937 rng(5);
  for (auto [n_from, n_to] : {std::pair{1, 1}, {10, 3}, {500, 700}, {2000, 50}}) {
    const std::vector<Vec3f> from_points = randomPoints(n_from, rng, 0.1f);
    std::vector<Vec3f> to_points = randomPoints(n_to, rng, 0.1f);
    for (auto& p : to_points) p += Vec3f(0.3f, 0.f, 0.2f);  // partly overlapping patches
    const KdTree from(from_points), to(to_points);
    // The tree sums in its own point order; a linear scan in that order gives the same sum.
    double sum = 0.0;
    for (const Vec3f& p : from.orderedPoints()) sum += bruteNearestDistance(to_points, p);
    const double brute_mean = sum / double(n_from);
    EXPECT_DOUBLE_EQ(to.meanNearestDistanceFrom(from), brute_mean);
    const double bound = to.meanDistanceLowerBoundFrom(from);
    EXPECT_GE(bound, 0.0);
    EXPECT_LE(bound, brute_mean);
  }
  // Far apart clouds: the box bound is close to the true mean (within the clouds' extents).
  const std::vector<Vec3f> a = randomPoints(300, rng);
  std::vector<Vec3f> b = randomPoints(300, rng);
  for (auto& p : b) p += Vec3f(10.f, 0.f, 0.f);
  const KdTree ta(a), tb(b);
  EXPECT_GT(tb.meanDistanceLowerBoundFrom(ta), 6.0);
  EXPECT_LE(tb.meanDistanceLowerBoundFrom(ta), tb.meanNearestDistanceFrom(ta));
  const KdTree empty;
  EXPECT_EQ(tb.meanNearestDistanceFrom(empty), 0.0);
  EXPECT_TRUE(std::isinf(empty.meanNearestDistanceFrom(ta)));
  EXPECT_EQ(tb.meanDistanceLowerBoundFrom(empty), 0.0);
  EXPECT_TRUE(std::isinf(empty.meanDistanceLowerBoundFrom(ta)));
}

TEST(CoreKdTree, OrderedPointsArePermutationWithOriginalIndices) {
  std::mt19937 rng(6);
  const std::vector<Vec3f> points = randomPoints(1000, rng);
  const KdTree tree(points);
  ASSERT_EQ(tree.orderedPoints().size(), points.size());
  std::vector<int> seen;
  for (size_t i = 0; i < points.size(); ++i) {
    const int original = tree.originalIndex(i);
    ASSERT_GE(original, 0);
    ASSERT_LT(original, int(points.size()));
    EXPECT_EQ(tree.orderedPoints()[i], points[original]);
    seen.push_back(original);
  }
  std::sort(seen.begin(), seen.end());
  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(seen, all);
}

TEST(CoreKdTree, EmptyTreeAnswersNothing) {
  const KdTree tree{std::vector<Vec3f>{}};
  EXPECT_TRUE(tree.empty());
  EXPECT_EQ(tree.nearest(Vec3f::Zero()), Hit(0.f, -1));
  EXPECT_TRUE(tree.nearestK(Vec3f::Zero(), 3).empty());
  EXPECT_TRUE(treeWithin(tree, Vec3f::Zero(), 1.f).empty());
  const KdTree single(std::vector<Vec3f>{Vec3f(1, 2, 3)});
  EXPECT_EQ(single.nearest(Vec3f(1, 2, 3), 0), Hit(0.f, -1));  // the only point is excluded
  EXPECT_TRUE(single.nearestK(Vec3f::Zero(), 0).empty());
  EXPECT_EQ(single.nearest(Vec3f(1, 2, 5)), Hit(4.f, 0));
}

}  // namespace
}  // namespace nvd
