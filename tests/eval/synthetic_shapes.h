#pragma once
// Hand-checkable evaluation layouts built in code: square planar patches sampled on a
// regular grid, far apart from each other, each with one edge curve (a sampled segment)
// whose two endpoints are vertices. Distances between different primitives are >= 0.3,
// so every expected number in the tests follows from the construction alone.
#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "eval/evaluation_layout.h"

namespace nvd::eval::testing {

inline std::vector<Vec3f> sampledSquare(const Vec3f& corner, const Vec3f& u, const Vec3f& v, float side, int per_side) {
  std::vector<Vec3f> points;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      points.push_back(corner + u * (side * i / (per_side - 1)) + v * (side * j / (per_side - 1)));
  return points;
}

inline std::vector<Vec3f> sampledSegment(const Vec3f& a, const Vec3f& b, int count) {
  std::vector<Vec3f> points;
  for (int i = 0; i < count; ++i) points.push_back(a + (b - a) * (float(i) / float(count - 1)));
  return points;
}

// `patches` horizontal squares of side 0.3 at x = 0.6 k, z = 0.4 (k odd) or 0; curve k runs
// along the y = -0.05 line beside square k (0.05 away), vertices are the curve ends.
inline EvaluationLayout separatedPatches(int patches = 4, int per_side = 31) {
  EvaluationLayout layout;
  const float side = 0.3f;
  for (int k = 0; k < patches; ++k) {
    const Vec3f corner(0.6f * k, 0.0f, (k % 2) ? 0.4f : 0.0f);
    layout.surfaces.push_back(sampledSquare(corner, Vec3f::UnitX(), Vec3f::UnitY(), side, per_side));
    const Vec3f a = corner + Vec3f(0, -0.05f, 0), b = corner + Vec3f(side, -0.05f, 0);
    layout.curves.push_back(sampledSegment(a, b, 301));
    layout.vertices.push_back(a);
    layout.vertices.push_back(b);
    layout.fe.emplace_back(k, k);
    layout.ev.emplace_back(k, 2 * k);
    layout.ev.emplace_back(k, 2 * k + 1);
  }
  std::sort(layout.fe.begin(), layout.fe.end());
  std::sort(layout.ev.begin(), layout.ev.end());
  return layout;
}

// Renumbers every category with a random permutation and rewrites FE/EV to match.
inline EvaluationLayout permuted(const EvaluationLayout& in, unsigned seed, std::vector<int>* surface_perm = nullptr) {
  std::mt19937 rng(seed);
  auto makePerm = [&](size_t n) {
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    return perm;  // old index i -> new index perm[i]
  };
  const auto sp = makePerm(in.surfaces.size()), cp = makePerm(in.curves.size()), vp = makePerm(in.vertices.size());
  EvaluationLayout out;
  out.surfaces.resize(in.surfaces.size());
  out.curves.resize(in.curves.size());
  out.vertices.resize(in.vertices.size());
  for (size_t i = 0; i < sp.size(); ++i) out.surfaces[sp[i]] = in.surfaces[i];
  for (size_t i = 0; i < cp.size(); ++i) out.curves[cp[i]] = in.curves[i];
  for (size_t i = 0; i < vp.size(); ++i) out.vertices[vp[i]] = in.vertices[i];
  for (auto [s, c] : in.fe) out.fe.emplace_back(sp[s], cp[c]);
  for (auto [c, v] : in.ev) out.ev.emplace_back(cp[c], vp[v]);
  std::sort(out.fe.begin(), out.fe.end());
  std::sort(out.ev.begin(), out.ev.end());
  if (surface_perm) *surface_perm = sp;
  return out;
}

}  // namespace nvd::eval::testing
