#pragma once
// Perturbs every point by isotropic Gaussian noise with per-axis standard deviation
// sigma_fraction * bbox_diagonal (the paper's stress test: 0.01 of the diagonal).
// Normals are left as sampled.
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace nvd::cad {

void addGaussianNoise(std::vector<Vec3d>& points, double sigma_fraction, double bbox_diagonal, uint64_t seed);

}  // namespace nvd::cad
