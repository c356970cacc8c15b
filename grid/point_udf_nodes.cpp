// The CPU point UDF at chosen nodes (grid/point_udf_nodes.h): per node, the nearest point
// q_ref at d_ref, the closest tangent disk among the points within d_ref + max radius
// (no farther disk can be closer), and the blend w = clamp((d_ref - band) / (blend_end -
// band), 0, 1) of the two distances and directions.
#include "grid/point_udf_nodes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "grid/udf_kernels.h"

namespace nvd::grid {

PointUdfNodes::PointUdfNodes(const PointCloud& cloud, int resolution, const UdfOptions& o)
    : points_(cloud.points), resolution_(resolution), options_(o) {
  if (resolution < 2 || resolution > 1024)
    throw Error("udf: resolution " + std::to_string(resolution) + " is outside 2..1024");
  if (cloud.size() == 0) throw Error("udf: the point cloud is empty");
  spacing_ = float(gridSpacing(resolution));
  tree_ = KdTree(points_);
  if (o.surface_aware) {
    disks_ = computePointDisksReference(cloud, o);
    for (const auto& d : disks_) max_radius_ = std::max(max_radius_, d.radius);
  }
}

void PointUdfNodes::evaluate(int i, int j, int k, float out[4]) const {
  const Vec3f x(-1.f + float(i) * spacing_, -1.f + float(j) * spacing_, -1.f + float(k) * spacing_);
  auto store = [&](float d, const Vec3f& g) {
    out[0] = d;
    for (int a = 0; a < 3; ++a) out[1 + a] = g[a];
  };
  const auto [d2, nearest] = tree_.nearest(x);
  const float d_ref = std::sqrt(d2);
  const Vec3f q_ref = points_[nearest];
  const Vec3f g_ref = d_ref > 0.f ? Vec3f((q_ref - x) / d_ref) : Vec3f(0.f, 0.f, 1.f);
  if (!options_.surface_aware) {
    store(d_ref, g_ref);
    return;
  }
  const float band = options_.band, blend_end = std::max(options_.blend_end, options_.band);
  float best2 = 1e30f;
  int best = -1;
  Vec3f best_q = x;
  tree_.forEachWithin(x, d_ref + max_radius_, [&](int p) {
    const Vec3f q = closestOnDisk(x, disks_[p].centre, disks_[p].normal, disks_[p].radius);
    const float e2 = (q - x).squaredNorm();
    if (e2 < best2 || (e2 == best2 && p < best)) {
      best2 = e2;
      best = p;
      best_q = q;
    }
  });
  const float d_disk = std::sqrt(best2);
  const Vec3f g_disk = d_disk > 0.f ? Vec3f((best_q - x) / d_disk) : Vec3f(-disks_[best].normal);
  const float w = std::clamp((d_ref - band) / std::max(blend_end - band, 1e-12f), 0.f, 1.f);
  Vec3f g = (1.f - w) * g_disk + w * g_ref;
  const float len = g.norm();
  store((1.f - w) * d_disk + w * d_ref, len > 0.f ? Vec3f(g / len) : g_ref);
}

UdfGrid PointUdfNodes::box(const NodeBox& b) const {
  if (b.edge < 1) throw Error("udf: a node box needs an edge of at least 1, not " + std::to_string(b.edge));
  UdfGrid grid(b.edge, 4);
  tbb::parallel_for(0, b.edge, [&](int a) {
    for (int c = 0; c < b.edge; ++c)
      for (int e = 0; e < b.edge; ++e) {
        float* out = &grid.at(a, c, e, 0);
        if (!b.inGrid(a, c, e, resolution_)) {
          out[0] = std::numeric_limits<float>::infinity();
          out[1] = out[2] = out[3] = 0.f;
          continue;
        }
        evaluate(b.first[0] + a, b.first[1] + c, b.first[2] + e, out);
      }
  });
  return grid;
}

}  // namespace nvd::grid
