#include "fit/brep/solid_occupancy.h"

#include <array>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/kd_tree.h"
#include "fit/brep/depth_flood.h"

namespace nvd::fit {

namespace {

constexpr std::array<std::array<int, 3>, 6> kFaceSteps{
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

// 6-connected components of the nodes whose occupancy is `side`, numbered from 0 in node
// order; -1 elsewhere.
std::vector<int32_t> componentsOf(const Grid3<int8_t>& occ, int8_t side, int32_t& count) {
  const int R = occ.resolution;
  const size_t RR = size_t(R) * R;
  std::vector<int32_t> id(occ.nodeCount(), -1);
  count = 0;
  std::vector<size_t> stack;
  for (size_t start = 0; start < occ.nodeCount(); ++start) {
    if (occ.data[start] != side || id[start] >= 0) continue;
    id[start] = count;
    stack.push_back(start);
    while (!stack.empty()) {
      const size_t n = stack.back();
      stack.pop_back();
      const int i = int(n / RR), j = int((n / R) % R), k = int(n % R);
      for (const auto& s : kFaceSteps) {
        const int a = i + s[0], b = j + s[1], c = k + s[2];
        if (a < 0 || b < 0 || c < 0 || a >= R || b >= R || c >= R) continue;
        const size_t m = occ.node(a, b, c);
        if (occ.data[m] != side || id[m] >= 0) continue;
        id[m] = count;
        stack.push_back(m);
      }
    }
    ++count;
  }
  return id;
}

// Per inside component (all enclosed by now), whether the points' normals look into it
// (solid_occupancy.h). A probe counts only where the point is the nearest surface it sees (d at
// the probe about the probe's reach): the inward probe of a shell's outer side crosses the
// inner side and lands in the cavity, but nearer to the inner side than to its own point.
std::vector<char> cavities(const Grid3<int8_t>& occ, const std::vector<int32_t>& id, size_t count,
                           const UdfGrid& udf, const PointCloud& points, const OccupancyOptions& o) {
  const int R = occ.resolution;
  const double h = gridSpacing(R);
  const double reach = (o.far_voxels + o.probe_voxels) * h;
  std::vector<size_t> front(count, 0), back(count, 0);
  const auto component = [&](const Vec3d& q) -> int32_t {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = int(std::lround((q[a] + 1.0) * 0.5 * (R - 1)));
      if (c[a] < 0 || c[a] >= R) return -1;
    }
    const size_t v = occ.node(c[0], c[1], c[2]);
    return udf.data[size_t(udf.channels) * v] >= reach - h ? id[v] : -1;
  };
  for (size_t n = 0; n < points.size(); ++n) {
    const Vec3d p = points.points[n].cast<double>(), normal = points.normals[n].cast<double>().normalized();
    if (const int32_t c = component(p + reach * normal); c >= 0) ++front[c];
    if (const int32_t c = component(p - reach * normal); c >= 0) ++back[c];
  }
  std::vector<char> cavity(count, 0);
  for (size_t c = 0; c < count; ++c)
    cavity[c] = front[c] >= o.min_cavity_probes && double(front[c]) > o.cavity_ratio * double(back[c]);
  return cavity;
}

// The far nodes on the grid's border: the outside's seeds.
std::vector<std::pair<size_t, int8_t>> borderSeeds(const UdfGrid& udf, float far) {
  const int R = udf.resolution;
  std::vector<std::pair<size_t, int8_t>> seeds;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k)
        if ((i == 0 || j == 0 || k == 0 || i == R - 1 || j == R - 1 || k == R - 1) && udf.at(i, j, k, 0) > far)
          seeds.emplace_back(udf.node(i, j, k), kOutside);
  return seeds;
}

}  // namespace

Grid3<int8_t> solidOccupancy(const UdfGrid& udf, const PointCloud& points, const OccupancyOptions& options) {
  const int R = udf.resolution;
  if (R < 2 || udf.channels < 1 || udf.data.size() != udf.nodeCount() * size_t(udf.channels))
    throw Error("solid occupancy: the UDF grid is empty or malformed (resolution " + std::to_string(R) + ")");
  const double h = gridSpacing(R);
  const float far = float(options.far_voxels * h);
  const double level = options.depth_level_voxels * h;
  const std::vector<std::pair<size_t, int8_t>> border = borderSeeds(udf, far);
  // Inside seeds: far nodes the border's flood never reaches (enclosed), and those it reaches
  // only through a neck much shallower than they are deep (a leak through a gap in the shell).
  const DepthFlood open = floodByDepth(udf, far, border, level);
  const auto basin_depth = uint16_t(std::lround(options.basin_depth_voxels / options.depth_level_voxels));
  const auto behindNeck = [&](size_t n) {
    return open.label[n] != 0 && open.levelOf(udf.data[size_t(udf.channels) * n]) > open.pass[n] + basin_depth;
  };
  Grid3<int8_t> occ(R, 1, kUnknown);
  bool leak = false;
  for (size_t n = 0; n < udf.nodeCount(); ++n)
    if (udf.data[size_t(udf.channels) * n] > far) {
      occ.data[n] = open.label[n] == 0 ? kInside : kOutside;
      leak = leak || behindNeck(n);
    }
  // Each far node goes to the side whose flood reaches it first, deepest first: a leak's neck
  // is split where the two floods meet. Without a leak the border's flood already says it.
  if (leak) {
    std::vector<std::pair<size_t, int8_t>> seeds = border;
    for (size_t n = 0; n < occ.nodeCount(); ++n)
      if (occ.data[n] == kInside || behindNeck(n)) seeds.emplace_back(n, kInside);
    const DepthFlood sides = floodByDepth(udf, far, seeds, level);
    for (size_t n = 0; n < occ.nodeCount(); ++n) occ.data[n] = sides.label[n];
  }
  if (!points.hasNormals()) return occ;
  int32_t count = 0;
  const std::vector<int32_t> id = componentsOf(occ, kInside, count);
  const std::vector<char> cavity = cavities(occ, id, size_t(count), udf, points, options);
  for (size_t n = 0; n < occ.nodeCount(); ++n)
    if (id[n] >= 0 && cavity[id[n]]) occ.data[n] = kOutside;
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
