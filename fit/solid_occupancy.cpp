#include "fit/solid_occupancy.h"

#include <array>
#include <vector>

#include "core/error.h"
#include "core/kd_tree.h"

namespace nvd::fit {

Grid3<int8_t> solidOccupancy(const UdfGrid& udf, const OccupancyOptions& options) {
  const int R = udf.resolution;
  if (R < 2 || udf.channels < 1 || udf.data.size() != udf.nodeCount() * size_t(udf.channels))
    throw Error("solid occupancy: the UDF grid is empty or malformed (resolution " + std::to_string(R) + ")");
  const float far = float(options.far_voxels * gridSpacing(R));
  Grid3<int8_t> occ(R, 1, kUnknown);
  // Far nodes start as inside; a 6-neighbour flood fill from the far border nodes turns
  // their components outside.
  std::vector<size_t> stack;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        if (!(udf.at(i, j, k, 0) > far)) continue;
        const bool border = i == 0 || j == 0 || k == 0 || i == R - 1 || j == R - 1 || k == R - 1;
        occ.at(i, j, k) = border ? kOutside : kInside;
        if (border) stack.push_back(occ.node(i, j, k));
      }
  const size_t RR = size_t(R) * R;
  while (!stack.empty()) {
    const size_t n = stack.back();
    stack.pop_back();
    const int i = int(n / RR), j = int((n / R) % R), k = int(n % R);
    const std::array<std::array<int, 3>, 6> steps{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    for (const auto& s : steps) {
      const int a = i + s[0], b = j + s[1], c = k + s[2];
      if (a < 0 || b < 0 || c < 0 || a >= R || b >= R || c >= R) continue;
      int8_t& v = occ.at(a, b, c);
      if (v != kInside) continue;
      v = kOutside;
      stack.push_back(occ.node(a, b, c));
    }
  }
  return occ;
}

PointCloud orientedSurfacePoints(const UdfGrid& udf, const Grid3<int8_t>& occupancy, const PointCloud& points,
                                 const OccupancyOptions& options, double shell_voxels, double reach_voxels) {
  const int R = udf.resolution;
  if (occupancy.resolution != R || udf.channels < 4)
    throw Error("oriented surface points: the UDF needs 4 channels and the occupancy its resolution");
  const double h = gridSpacing(R);
  const float limit = float((options.far_voxels + shell_voxels) * h);
  PointCloud views;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const int8_t side = occupancy.at(i, j, k);
        const float d = udf.at(i, j, k, 0);
        if (side == kUnknown || !(d <= limit)) continue;
        const Vec3f g(udf.at(i, j, k, 1), udf.at(i, j, k, 2), udf.at(i, j, k, 3));
        const float norm = g.norm();
        if (!(norm > 0.5f)) continue;
        const Vec3f dir = g / norm;
        views.points.push_back(occupancy.position(i, j, k).cast<float>() + d * dir);
        views.normals.push_back(side == kOutside ? Vec3f(-dir) : dir);
      }
  if (points.points.empty() || views.points.empty()) return views;
  const KdTree tree(views.points);
  const float reach2 = float(reach_voxels * h * reach_voxels * h);
  PointCloud out = views;
  for (size_t n = 0; n < points.size(); ++n) {
    const auto [d2, idx] = tree.nearest(points.points[n]);
    if (idx < 0 || d2 > reach2) continue;
    Vec3f normal = views.normals[idx];
    if (points.hasNormals()) normal = points.normals[n].dot(normal) >= 0 ? points.normals[n] : Vec3f(-points.normals[n]);
    out.points.push_back(points.points[n]);
    out.normals.push_back(normal);
  }
  return out;
}

OccupancyCounts countOccupancy(const Grid3<int8_t>& occupancy) {
  OccupancyCounts c;
  for (size_t n = 0; n < occupancy.nodeCount(); ++n) {
    const int8_t v = occupancy.data[n * occupancy.channels];
    if (v > 0) ++c.inside;
    else if (v < 0) ++c.outside;
    else ++c.unknown;
  }
  return c;
}

}  // namespace nvd::fit
