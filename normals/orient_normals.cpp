#include "normals/orient_normals.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

#include "core/kd_tree.h"

namespace nvd::normals {

namespace {

// Voxels of the points' padded bounding box: occupied (a sample within the dilation), outside
// (empty and reachable from the border), or enclosed (empty, not reachable).
class Occupancy {
 public:
  Occupancy(const std::vector<Vec3f>& points, double spacing, const OrientOptions& o) {
    Vec3d lo = Vec3d::Constant(1e300), hi = Vec3d::Constant(-1e300);
    for (const Vec3f& p : points) lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
    const int pad = o.dilation_voxels + 2;
    voxel_ = std::max(o.voxel_spacings * spacing, (hi - lo).maxCoeff() / double(o.max_voxels_per_axis - 2 * pad));
    if (!(voxel_ > 0)) voxel_ = 1;
    origin_ = lo - Vec3d::Constant(pad * voxel_);
    for (int a = 0; a < 3; ++a) size_[a] = int(std::ceil((hi[a] - lo[a]) / voxel_)) + 2 * pad + 1;
    state_.assign(size_t(size_[0]) * size_[1] * size_[2], kEmpty);
    markOccupied(points, o.dilation_voxels);
    floodOutside();
  }

  double voxel() const { return voxel_; }
  bool enclosesVolume() const { return std::count(state_.begin(), state_.end(), kEmpty) > 0; }

  // The first distance along `direction` from `p` at which the outside is met, in steps of half
  // a voxel up to `reach`; +inf when it is not met.
  double outsideDistance(const Vec3d& p, const Vec3d& direction, double reach) const {
    const double step = 0.5 * voxel_;
    for (double t = step; t <= reach; t += step)
      if (stateAt(p + t * direction) == kOutside) return t;
    return std::numeric_limits<double>::infinity();
  }

 private:
  static constexpr uint8_t kEmpty = 0, kOccupied = 1, kOutside = 2;

  size_t index(int x, int y, int z) const { return (size_t(x) * size_[1] + y) * size_[2] + z; }
  uint8_t stateAt(const Vec3d& p) const {
    const Eigen::Vector3i v = ((p - origin_) / voxel_).array().floor().cast<int>();
    for (int a = 0; a < 3; ++a)
      if (v[a] < 0 || v[a] >= size_[a]) return kOutside;
    return state_[index(v.x(), v.y(), v.z())];
  }

  void markOccupied(const std::vector<Vec3f>& points, int dilation) {
    for (const Vec3f& p : points) {
      const Eigen::Vector3i v = ((p.cast<double>() - origin_) / voxel_).array().floor().cast<int>();
      for (int dx = -dilation; dx <= dilation; ++dx)
        for (int dy = -dilation; dy <= dilation; ++dy)
          for (int dz = -dilation; dz <= dilation; ++dz)
            state_[index(v.x() + dx, v.y() + dy, v.z() + dz)] = kOccupied;
    }
  }

  // Breadth-first over face neighbours from every empty border voxel.
  void floodOutside() {
    std::vector<size_t> stack;
    auto visit = [&](int x, int y, int z) {
      if (x < 0 || y < 0 || z < 0 || x >= size_[0] || y >= size_[1] || z >= size_[2]) return;
      const size_t i = index(x, y, z);
      if (state_[i] != kEmpty) return;
      state_[i] = kOutside;
      stack.push_back(i);
    };
    for (int x = 0; x < size_[0]; ++x)
      for (int y = 0; y < size_[1]; ++y) visit(x, y, 0), visit(x, y, size_[2] - 1);
    for (int x = 0; x < size_[0]; ++x)
      for (int z = 0; z < size_[2]; ++z) visit(x, 0, z), visit(x, size_[1] - 1, z);
    for (int y = 0; y < size_[1]; ++y)
      for (int z = 0; z < size_[2]; ++z) visit(0, y, z), visit(size_[0] - 1, y, z);
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      const int z = int(i % size_[2]), y = int((i / size_[2]) % size_[1]), x = int(i / (size_t(size_[1]) * size_[2]));
      visit(x - 1, y, z), visit(x + 1, y, z), visit(x, y - 1, z), visit(x, y + 1, z), visit(x, y, z - 1), visit(x, y, z + 1);
    }
  }

  double voxel_ = 1;
  Vec3d origin_;
  int size_[3] = {0, 0, 0};
  std::vector<uint8_t> state_;
};

// The distance along `direction` from p at which the ray first passes a sample (within
// `hit_spacings` of one), from 1.5 spacings out (the point's own surface stays farther) to
// `reach`; +inf when it passes none.
double firstSampleAlong(const KdTree& tree, const Vec3d& p, const Vec3d& direction, double spacing, double reach,
                        const OrientOptions& o) {
  const double hit = o.hit_spacings * spacing;
  for (double t = 1.5 * spacing; t <= reach; t += 0.4 * spacing) {
    const auto [d2, index] = tree.nearest((p + t * direction).cast<float>());
    if (index >= 0 && d2 <= hit * hit) return t;
  }
  return std::numeric_limits<double>::infinity();
}

// A wall too thin for the occupancy to tell its sides: the material lies toward the wall's
// other side, which a ray from the point meets much sooner inward than anything outward.
void orientByFacingWall(Orientation& o, std::vector<char>& decided, const std::vector<Vec3f>& points, double spacing,
                        double reach, const OrientOptions& options) {
  const KdTree tree(points);
  for (size_t i = 0; i < points.size(); ++i) {
    if (decided[i]) continue;
    const Vec3d p = points[i].cast<double>(), n = o.normals[i].cast<double>();
    const double ahead = firstSampleAlong(tree, p, n, spacing, reach, options);
    const double behind = firstSampleAlong(tree, p, -n, spacing, reach, options);
    const double nearer = std::min(ahead, behind), farther = std::max(ahead, behind);
    if (!(nearer <= reach) || farther < options.wall_ratio * nearer) continue;
    if (ahead < behind) o.normals[i] = -o.normals[i];
    decided[i] = 1;
    ++o.by_wall;
  }
}

// Signs spread from the decided points over the neighbour graph, the most parallel pair
// first, so that a sign crosses a sharp edge only where nothing smoother reaches.
void propagateSigns(Orientation& o, std::vector<char>& decided, const std::vector<std::vector<int>>& neighbours,
                    const std::vector<Vec3f>& points, double max_off_plane) {
  using Edge = std::pair<float, std::pair<int, int>>;  // (|cos|, (from, to))
  std::priority_queue<Edge> queue;
  auto pushEdges = [&](int i) {
    for (int j : neighbours[i]) {
      const Vec3f offset = points[j] - points[i];
      if (decided[j] || std::abs(offset.dot(o.normals[i])) > max_off_plane * offset.norm()) continue;
      queue.push({std::abs(o.normals[i].dot(o.normals[j])), {i, j}});
    }
  };
  const size_t n = points.size();
  for (size_t i = 0; i < n; ++i)
    if (decided[i]) pushEdges(int(i));
  size_t next_seed = 0;
  std::vector<uint32_t> seen_in_round(n, 0);  // round stamps: no clearing per component
  uint32_t round = 0;
  while (true) {
    while (!queue.empty()) {
      const auto [from, to] = queue.top().second;
      queue.pop();
      if (decided[to]) continue;
      if (o.normals[from].dot(o.normals[to]) < 0) o.normals[to] = -o.normals[to];
      decided[to] = 1;
      ++o.by_neighbours;
      pushEdges(to);
    }
    // A part of the graph no decided point reaches: its point of largest x points toward +x.
    while (next_seed < n && decided[next_seed]) ++next_seed;
    if (next_seed == n) return;
    int seed = int(next_seed);
    std::vector<int> component{seed};
    seen_in_round[seed] = ++round;
    for (size_t c = 0; c < component.size(); ++c)
      for (int j : neighbours[component[c]])
        if (!decided[j] && seen_in_round[j] != round) seen_in_round[j] = round, component.push_back(j);
    for (int c : component)
      if (points[c].x() > points[seed].x()) seed = c;
    if (o.normals[seed].x() < 0) o.normals[seed] = -o.normals[seed];
    decided[seed] = 1;
    ++o.by_neighbours;
    pushEdges(seed);
  }
}

}  // namespace

Orientation orientNormals(const std::vector<Vec3f>& points, const std::vector<Vec3f>& normals,
                          const std::vector<std::vector<int>>& neighbours, double spacing,
                          const OrientOptions& options) {
  Orientation o;
  o.normals = normals;
  if (points.empty()) return o;
  const Occupancy occupancy(points, spacing, options);
  o.encloses_volume = occupancy.enclosesVolume();
  const double reach = options.reach_voxels * occupancy.voxel();
  const double margin = options.decisive_voxels * occupancy.voxel();
  std::vector<char> decided(points.size(), 0);
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3d p = points[i].cast<double>(), n = normals[i].cast<double>();
    const double ahead = occupancy.outsideDistance(p, n, reach), behind = occupancy.outsideDistance(p, -n, reach);
    if (!(std::min(ahead, behind) <= reach) || std::abs(ahead - behind) < margin) continue;
    if (behind < ahead) o.normals[i] = -normals[i];
    decided[i] = 1;
    ++o.by_outside;
  }
  orientByFacingWall(o, decided, points, spacing, reach, options);
  propagateSigns(o, decided, neighbours, points, options.max_off_plane);
  return o;
}

}  // namespace nvd::normals
