#include "bench/synthetic_patches.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "core/geometry.h"
#include "net/architecture.h"

namespace nvd::bench {

namespace {

using ClosestPoint = std::function<Vec3d(const Vec3d&)>;

struct Parameters {  // splitmix64, so patch n is the same on every machine
  uint64_t state;
  double next(double lo, double hi) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * double(z >> 11) * 0x1.0p-53;
  }
  Vec3d vec(double lo, double hi) { return {next(lo, hi), next(lo, hi), next(lo, hi)}; }
  Vec3d direction() { return vec(-1, 1).normalized(); }
};

ClosestPoint sphere(Vec3d centre, double radius) {
  return [=](const Vec3d& p) {
    Vec3d v = p - centre;
    if (v.norm() < 1e-12) v = Vec3d::UnitX();
    return Vec3d(centre + radius * v.normalized());
  };
}

// Axis-aligned box surface: outside, the clamp; inside, the nearest face.
ClosestPoint box(Vec3d centre, Vec3d half) {
  return [=](const Vec3d& p) {
    Vec3d l = p - centre;
    const bool inside = (l.cwiseAbs().array() <= half.array()).all();
    if (!inside) return Vec3d(centre + l.cwiseMax(-half).cwiseMin(half));
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (half[a] - std::abs(l[a]) < half[axis] - std::abs(l[axis])) axis = a;
    l[axis] = l[axis] < 0 ? -half[axis] : half[axis];
    return Vec3d(centre + l);
  };
}

ClosestPoint cylinder(Vec3d point_on_axis, Vec3d axis, double radius) {
  return [=](const Vec3d& p) {
    const Vec3d v = p - point_on_axis;
    const double t = v.dot(axis);
    Vec3d radial = v - t * axis;
    if (radial.norm() < 1e-12) radial = axis.unitOrthogonal();
    return Vec3d(point_on_axis + t * axis + radius * radial.normalized());
  };
}

ClosestPoint plane(Vec3d point, Vec3d normal) {
  return [=](const Vec3d& p) { return Vec3d(p - (p - point).dot(normal) * normal); };
}

// Unsigned distance to the nearest of `surfaces` and the unit direction to its foot point.
void udfSample(const std::vector<ClosestPoint>& surfaces, const Vec3d& p, float* d, float* g, size_t g_stride) {
  double best = std::numeric_limits<double>::infinity();
  Vec3d foot = p;
  for (const ClosestPoint& closest : surfaces) {
    const Vec3d q = closest(p);
    const double dist = (q - p).norm();
    if (dist < best) best = dist, foot = q;
  }
  const Vec3d dir = best > 1e-12 ? Vec3d((foot - p) / best) : Vec3d::Zero();
  *d = float(best);
  for (int c = 0; c < 3; ++c) g[size_t(c) * g_stride] = float(dir[c]);
}

}  // namespace

UdfGrid syntheticUdfGrid(int resolution) {
  const std::vector<ClosestPoint> surfaces{box(Vec3d::Zero(), Vec3d(0.5, 0.35, 0.25)),
                                           cylinder(Vec3d(0.5, 0.0, 0.0), Vec3d::UnitZ(), 0.15),
                                           sphere(Vec3d(-0.45, 0.2, 0.1), 0.2)};
  UdfGrid grid(resolution, 4);
  for (int i = 0; i < resolution; ++i)
    for (int j = 0; j < resolution; ++j)
      for (int k = 0; k < resolution; ++k) {
        float* node = &grid.at(i, j, k, 0);
        udfSample(surfaces, grid.position(i, j, k), node, node + 1, 1);
      }
  return grid;
}

std::vector<float> syntheticUdfPatches(int count) {
  constexpr int S = net::kPatchSize;
  const double spacing = 2.0 / 255.0;  // node spacing of the authors' 256^3 grid
  const double half_extent = 0.5 * (S - 1) * spacing;
  std::vector<float> out(size_t(std::max(count, 0)) * 4 * net::kPatchVoxels);
  for (int n = 0; n < count; ++n) {
    Parameters rng{0x5eedULL + uint64_t(n) * 7919};
    std::vector<ClosestPoint> surfaces;
    switch (n % 4) {
      case 0:  // sphere meeting a box
        surfaces.push_back(sphere(rng.vec(-0.05, 0.05), rng.next(0.06, 0.1)));
        surfaces.push_back(box(rng.vec(0.05, 0.1), rng.vec(0.04, 0.08)));
        break;
      case 1:  // cylinder standing on a plane
        surfaces.push_back(cylinder(rng.vec(-0.03, 0.03), rng.direction(), rng.next(0.04, 0.08)));
        surfaces.push_back(plane(rng.vec(-0.06, -0.02), rng.direction()));
        break;
      case 2:  // a sharp edge: two planes
        surfaces.push_back(plane(rng.vec(-0.02, 0.02), rng.direction()));
        surfaces.push_back(plane(rng.vec(-0.02, 0.02), rng.direction()));
        break;
      default:  // a box corner inside the patch
        surfaces.push_back(box(rng.vec(-0.1, -0.06), rng.vec(0.06, 0.1)));
        break;
    }
    float* patch = out.data() + size_t(n) * 4 * net::kPatchVoxels;
    for (int d = 0; d < S; ++d)
      for (int h = 0; h < S; ++h)
        for (int w = 0; w < S; ++w) {
          const Vec3d p(-half_extent + d * spacing, -half_extent + h * spacing, -half_extent + w * spacing);
          const size_t v = (size_t(d) * S + h) * S + w;
          udfSample(surfaces, p, &patch[v], &patch[net::kPatchVoxels + v], net::kPatchVoxels);
        }
  }
  return out;
}

}  // namespace nvd::bench
