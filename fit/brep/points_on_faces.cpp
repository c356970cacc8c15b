#include "fit/brep/points_on_faces.h"

#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/frame.h"
#include "core/kd_tree.h"
#include "fit/brep/write_brep_mesh.h"

namespace nvd::fit {

std::vector<char> pointsOnFaces(const TopoDS_Shape& shape, const std::vector<Vec3f>& points, double within) {
  std::vector<char> on(points.size(), 0);
  if (points.empty()) return on;
  const TriangleMesh mesh = triangulateBRep(shape, CanonicalFrame{}, within / 4).mesh;
  if (mesh.triangles.empty()) return on;
  // Rows parallel to each triangle's longest edge, `spacing` apart and sampled `spacing` apart
  // along, so a sliver costs its length, not its length squared.
  const double spacing = within / 2;
  std::vector<Vec3f> samples;
  for (const auto& t : mesh.triangles) {
    Vec3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    if ((c - a).norm() > (c - b).norm() && (c - a).norm() >= (b - a).norm()) std::swap(a, b);
    else if ((b - a).norm() > (c - b).norm()) std::swap(a, c);  // now b-c is the longest edge
    const Vec3f base = c - b;
    const double height = (a - b).cross(base).norm() / std::max(1e-12, double(base.norm()));
    const int rows = std::max(1, int(std::ceil(height / spacing)));
    for (int k = 0; k <= rows; ++k) {
      const float t_row = float(k) / float(rows);
      const Vec3f p = b + t_row * (a - b), q = c + t_row * (a - c);
      const int steps = std::max(1, int(std::ceil((q - p).norm() / spacing)));
      for (int i = 0; i <= steps; ++i) samples.push_back(p + (float(i) / float(steps)) * (q - p));
    }
  }
  const KdTree tree(samples);
  const float limit = float(within * within);
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) { on[i] = tree.nearest(points[i]).first <= limit; });
  return on;
}

double shareOfPointsOnFaces(const TopoDS_Shape& shape, const std::vector<Vec3f>& points, double within) {
  if (points.empty()) return 1.0;
  const std::vector<char> on = pointsOnFaces(shape, points, within);
  return double(std::count(on.begin(), on.end(), 1)) / double(points.size());
}

}  // namespace nvd::fit
