#include "cad/poisson_points.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <tbb/parallel_for.h>
#include <unordered_map>

#include "cad/sample_surface.h"
#include "core/error.h"

namespace nvd::cad {
namespace {

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return size_t(k.x * 73856093LL) ^ size_t(k.y * 19349663LL) ^ size_t(k.z * 83492791LL);
  }
};

}  // namespace

std::vector<size_t> pruneToPoissonDisk(const std::vector<Vec3d>& points, const std::vector<size_t>& order,
                                       double radius) {
  std::vector<size_t> kept;
  if (!(radius > 0.0)) return order;
  std::unordered_map<CellKey, std::vector<size_t>, CellHash> cells;
  cells.reserve(order.size());
  const double r2 = radius * radius;
  auto keyOf = [&](const Vec3d& p) {
    return CellKey{int64_t(std::floor(p.x() / radius)), int64_t(std::floor(p.y() / radius)),
                   int64_t(std::floor(p.z() / radius))};
  };
  for (size_t idx : order) {
    const Vec3d& p = points[idx];
    const CellKey k = keyOf(p);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          auto it = cells.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == cells.end()) continue;
          for (size_t q : it->second)
            if ((points[q] - p).squaredNorm() < r2) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    cells[k].push_back(idx);
    kept.push_back(idx);
  }
  return kept;
}

PoissonPoints poissonDiskPoints(const GroundTruth& gt, size_t count, uint64_t seed) {
  if (count == 0) throw Error("--points must be positive");
  double total_area = 0.0;
  for (const auto& s : gt.surfaces) total_area += s.area;
  if (!(total_area > 0.0)) throw Error("shape has no surface area to sample points on");

  const size_t oversampled = 10 * count;
  // Per B-Rep face, seeded by the face's index in the file and in the file's order (the
  // shuffle below depends on it): merged surfaces get the same points as their faces
  // unmerged, only their surface index differs.
  const std::vector<SurfaceFace> faces = facesOfSurfaces(gt);
  std::vector<PrimitiveSamples> per_face(faces.size());
  tbb::parallel_for(size_t(0), faces.size(), [&](size_t f) {
    const GtFace& face = *faces[f].face;
    const size_t n = size_t(std::ceil(double(oversampled) * face.area / total_area));
    per_face[f] = sampleFace(face.face, n, faces[f].surface, seed * 7919ull + 17 * uint64_t(face.index) + 1);
  });
  PrimitiveSamples dense = concatenateSamples(per_face);
  if (dense.size() < count) throw Error("could not draw enough surface samples for " + std::to_string(count) + " points");

  std::mt19937_64 rng(seed);
  std::vector<size_t> order(dense.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);

  // Disk packing on area A with n points has radius ~ sqrt(A / n); bracket around it.
  double lo = 0.0, hi = 2.0 * std::sqrt(total_area / double(count));
  while (pruneToPoissonDisk(dense.points, order, hi).size() >= count) hi *= 2.0;
  std::vector<size_t> best = order;
  double best_radius = 0.0;
  for (int iter = 0; iter < 30; ++iter) {
    const double mid = 0.5 * (lo + hi);
    std::vector<size_t> kept = pruneToPoissonDisk(dense.points, order, mid);
    if (kept.size() >= count) {
      lo = mid;
      best = std::move(kept);
      best_radius = mid;
      if (best.size() == count) break;
    } else {
      hi = mid;
    }
  }
  std::shuffle(best.begin(), best.end(), rng);
  best.resize(count);
  std::sort(best.begin(), best.end());

  PoissonPoints result;
  result.min_spacing = best_radius;
  for (size_t idx : best) {
    result.samples.points.push_back(dense.points[idx]);
    result.samples.normals.push_back(dense.normals[idx]);
    result.samples.primitive.push_back(dense.primitive[idx]);
  }
  return result;
}

}  // namespace nvd::cad
