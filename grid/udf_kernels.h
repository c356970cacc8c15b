#pragma once
// The UDF geometry of shaders/udf_geometry.glsl and shaders/udf_pca.glsl for the CPU
// references, in the same float arithmetic so GPU and CPU agree to rounding. The closest
// point on a triangle is core/closest_point_on_triangle.h (its float instantiation).
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/geometry.h"

namespace nvd::grid {

inline Vec3f closestOnDisk(const Vec3f& p, const Vec3f& c, const Vec3f& n, float r) {
  const Vec3f v = p - c;
  Vec3f t = v - v.dot(n) * n;
  const float len = t.norm();
  if (len > r) t *= r / len;
  return c + t;
}

// Smallest-eigenvalue unit eigenvector of the symmetric matrix (a00 a01 a02; a11 a12; a22).
inline Vec3f smallestEigenvector(float a00, float a01, float a02, float a11, float a12, float a22) {
  const float scale = std::max({std::abs(a00), std::abs(a01), std::abs(a02), std::abs(a11), std::abs(a12), std::abs(a22)});
  if (!(scale > 0.f)) return {0.f, 0.f, 1.f};
  a00 /= scale; a01 /= scale; a02 /= scale; a11 /= scale; a12 /= scale; a22 /= scale;
  const float q = (a00 + a11 + a22) / 3.f;
  const float p1 = a01 * a01 + a02 * a02 + a12 * a12;
  const float p2 = (a00 - q) * (a00 - q) + (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + 2.f * p1;
  const float p = std::sqrt(p2 / 6.f);
  if (!(p > 1e-12f)) return {0.f, 0.f, 1.f};
  const float b00 = (a00 - q) / p, b11 = (a11 - q) / p, b22 = (a22 - q) / p;
  const float b01 = a01 / p, b02 = a02 / p, b12 = a12 / p;
  const float det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const float phi = std::acos(std::clamp(det * 0.5f, -1.f, 1.f)) / 3.f;
  const float lambda = q + 2.f * p * std::cos(phi + 2.0943951f);
  const Vec3f r0(a00 - lambda, a01, a02), r1(a01, a11 - lambda, a12), r2(a02, a12, a22 - lambda);
  const Vec3f c01 = r0.cross(r1), c02 = r0.cross(r2), c12 = r1.cross(r2);
  Vec3f best = c01;
  float best_len = c01.squaredNorm();
  if (c02.squaredNorm() > best_len) { best = c02; best_len = c02.squaredNorm(); }
  if (c12.squaredNorm() > best_len) { best = c12; best_len = c12.squaredNorm(); }
  if (!(best_len > 1e-20f)) return {0.f, 0.f, 1.f};
  return best / std::sqrt(best_len);
}

}  // namespace nvd::grid
