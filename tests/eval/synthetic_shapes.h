#pragma once
// Hand-checkable evaluation layouts built in code: square planar patches sampled on a
// regular grid, far apart from each other, each with one edge curve (a sampled segment)
// whose two endpoints are vertices. Distances between different primitives are >= 0.3,
// so every expected number in the tests follows from the construction alone.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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

// A cube of side 0.9 (diagonal ~1.56, like the test frame) whose faces are split into n x n
// square patches: 6n^2 surfaces sampled uniformly at random with `density` points per unit
// area, the patch edges as curves (1000 samples per unit length) and the grid corners as
// vertices, with the FE/EV links of that subdivision. Used for timing large shapes.
inline EvaluationLayout subdividedCube(int n, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  const float side = 0.9f, step = side / n;
  EvaluationLayout layout;
  std::map<std::array<int, 3>, int> vertex_ids;             // grid coordinates (0..n) -> id
  std::map<std::pair<int, int>, int> curve_ids;              // (vertex a < vertex b) -> id
  auto gridVertex = [&](const std::array<int, 3>& g) {
    auto [it, added] = vertex_ids.emplace(g, int(layout.vertices.size()));
    if (added) layout.vertices.push_back(Vec3f(g[0], g[1], g[2]) * step - Vec3f::Constant(side / 2));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int high = 0; high < 2; ++high)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int ua = (axis + 1) % 3, va = (axis + 2) % 3;
          auto corner = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[axis] = high * n;
            g[ua] = i + di;
            g[va] = j + dj;
            return g;
          };
          const int surface = int(layout.surfaces.size());
          layout.surfaces.emplace_back();
          const int count = std::max(1, int(std::ceil(density * step * step)));
          const Vec3f origin = layout.vertices[gridVertex(corner(0, 0))];
          for (int k = 0; k < count; ++k) {
            Vec3f p = origin;
            p[ua] += step * unit(rng);
            p[va] += step * unit(rng);
            layout.surfaces.back().push_back(p);
          }
          const int quad[4] = {gridVertex(corner(0, 0)), gridVertex(corner(1, 0)), gridVertex(corner(1, 1)),
                               gridVertex(corner(0, 1))};
          for (int e = 0; e < 4; ++e) {
            const int a = std::min(quad[e], quad[(e + 1) % 4]), b = std::max(quad[e], quad[(e + 1) % 4]);
            auto [it, added] = curve_ids.emplace(std::make_pair(a, b), int(layout.curves.size()));
            if (added) {
              layout.curves.push_back(sampledSegment(layout.vertices[a], layout.vertices[b],
                                                     int(std::ceil(1000 * step)) + 1));
              layout.ev.emplace_back(it->second, a);
              layout.ev.emplace_back(it->second, b);
            }
            layout.fe.emplace_back(surface, it->second);
          }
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
