#include "normals/normal_accuracy.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/kd_tree.h"

namespace nvd::normals {

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t at = std::min(v.size() - 1, size_t(q * double(v.size())));
  std::nth_element(v.begin(), v.begin() + at, v.end());
  return v[at];
}

double degreesBetweenLines(const Vec3f& a, const Vec3f& b) {
  const double c = std::min(1.0, std::abs(double(a.normalized().dot(b.normalized()))));
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace

NormalAccuracy normalAccuracy(const std::vector<Vec3f>& points, const std::vector<Vec3f>& estimated,
                              const std::vector<Vec3f>& reference, double edge_distance, double edge_angle_degrees,
                              double signed_within_degrees) {
  if (estimated.size() != points.size() || reference.size() != points.size())
    throw Error("normal accuracy: the points, estimated and reference normals differ in count");
  NormalAccuracy a;
  if (points.empty()) return a;
  const KdTree tree(points);
  const double edge_cos = std::cos(edge_angle_degrees * M_PI / 180.0);
  std::vector<double> all, edge;
  size_t flipped = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const double angle = degreesBetweenLines(estimated[i], reference[i]);
    all.push_back(angle);
    if (angle <= signed_within_degrees && estimated[i].dot(reference[i]) < 0) ++flipped;
    bool near_edge = false;
    tree.forEachWithin(points[i], float(2 * edge_distance), [&](int j) {
      if (reference[j].normalized().dot(reference[i].normalized()) < edge_cos) near_edge = true;
    });
    if (near_edge) edge.push_back(angle);
  }
  a.median_degrees = quantile(all, 0.5);
  a.p95_degrees = quantile(all, 0.95);
  a.edge_median_degrees = quantile(edge, 0.5);
  a.edge_p95_degrees = quantile(edge, 0.95);
  a.edge_points = edge.size();
  a.flipped_share = double(flipped) / double(points.size());
  return a;
}

}  // namespace nvd::normals
