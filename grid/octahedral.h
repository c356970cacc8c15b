#pragma once
// Unit vectors in one uint32 (octahedral map, two snorm16), as shaders/cells_octahedral.glsl
// decodes them: halves the memory of the direction field for the cell passes.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/geometry.h"

namespace nvd::grid {

inline uint32_t encodeOctahedral(const Vec3f& g) {
  const float l1 = std::abs(g.x()) + std::abs(g.y()) + std::abs(g.z());
  float x = 0.f, y = 0.f;
  if (l1 > 0.f) {
    x = g.x() / l1;
    y = g.y() / l1;
    if (g.z() < 0.f) {
      const float fx = (1.f - std::abs(y)) * (x >= 0.f ? 1.f : -1.f);
      const float fy = (1.f - std::abs(x)) * (y >= 0.f ? 1.f : -1.f);
      x = fx;
      y = fy;
    }
  }
  auto snorm = [](float f) { return uint32_t(uint16_t(int16_t(std::lround(std::clamp(f, -1.f, 1.f) * 32767.f)))); };
  return snorm(x) | (snorm(y) << 16);
}

inline Vec3f decodeOctahedral(uint32_t packed) {
  auto unsnorm = [](uint32_t bits) { return std::clamp(float(int16_t(uint16_t(bits))) / 32767.f, -1.f, 1.f); };
  Vec3f v(unsnorm(packed & 0xffffu), unsnorm(packed >> 16), 0.f);
  v.z() = 1.f - std::abs(v.x()) - std::abs(v.y());
  if (v.z() < 0.f) {
    const float fx = (1.f - std::abs(v.y())) * (v.x() >= 0.f ? 1.f : -1.f);
    const float fy = (1.f - std::abs(v.x())) * (v.y() >= 0.f ? 1.f : -1.f);
    v.x() = fx;
    v.y() = fy;
  }
  const float len = v.norm();
  return len > 0.f ? Vec3f(v / len) : Vec3f(0.f, 0.f, 1.f);
}

}  // namespace nvd::grid
