#pragma once
// Shared helpers of the Vulkan U-Net tests: random data and the error measures.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "net/cpu_ops.h"

namespace nvd::testing {

inline void fillRandom(std::vector<float>& v, uint32_t seed, float lo = -1.f, float hi = 1.f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  for (float& x : v) x = u(rng);
}

inline net::Volume randomVolume(int c, int d, int h, int w, uint32_t seed) {
  net::Volume v(c, d, h, w);
  fillRandom(v.data, seed);
  return v;
}

inline net::ConvLayer randomConv(int in, int out, int kernel, uint32_t seed) {
  net::ConvLayer layer;
  layer.name = "test" + std::to_string(in) + "x" + std::to_string(out) + "k" + std::to_string(kernel);
  layer.in_channels = in;
  layer.out_channels = out;
  layer.kernel = kernel;
  layer.weight.resize(size_t(out) * in * kernel * kernel * kernel);
  layer.bias.resize(size_t(out));
  const float bound = std::sqrt(6.f / float(in * kernel * kernel * kernel));  // He-uniform: outputs stay O(1)
  fillRandom(layer.weight, seed, -bound, bound);
  fillRandom(layer.bias, seed + 1, -0.1f, 0.1f);
  return layer;
}

// Largest |a - b| / max(1, |b|): absolute error for values up to 1, relative above, so the
// bound means the same for the near-zero outputs of a ReLU and for large sums.
inline double maxRelativeError(const std::vector<float>& actual, const std::vector<float>& expected) {
  double worst = 0.0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const double e = std::abs(double(actual[i]) - double(expected[i])) / std::max(1.0, std::abs(double(expected[i])));
    if (!(e <= worst)) worst = e;  // NaN propagates
  }
  return worst;
}

// Normalised mean squared error sum (a-b)^2 / sum b^2 (ggml's test-backend-ops measure).
inline double nmse(const std::vector<float>& actual, const std::vector<float>& expected) {
  double num = 0.0, den = 0.0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const double d = double(actual[i]) - double(expected[i]);
    num += d * d;
    den += double(expected[i]) * double(expected[i]);
  }
  return den > 0 ? num / den : num;
}

}  // namespace nvd::testing
