#include "cad/add_gaussian_noise.h"

#include <random>

#include "core/error.h"

namespace nvd::cad {

void addGaussianNoise(std::vector<Vec3d>& points, double sigma_fraction, double bbox_diagonal, uint64_t seed) {
  if (!(sigma_fraction >= 0.0)) throw Error("--noise must be >= 0");
  if (sigma_fraction == 0.0) return;
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
  std::normal_distribution<double> gauss(0.0, sigma_fraction * bbox_diagonal);
  for (auto& p : points) p += Vec3d(gauss(rng), gauss(rng), gauss(rng));
}

}  // namespace nvd::cad
