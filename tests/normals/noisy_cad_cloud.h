#pragma once
// A CAD shape sampled as nvd gt samples it (10k Poisson-disk points in the canonical frame,
// diagonal 1.6), with Gaussian noise of a share of the diagonal on each axis: the bare cloud a
// scanner gives, beside the true positions and normals to score against.
#include <random>
#include <vector>

#include <TopoDS_Shape.hxx>

#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "core/geometry.h"

namespace nvd::test {

constexpr double kCanonicalDiagonal = 1.6;

struct Sample {
  PointCloud bare;                 // what a scanner gives: noisy points, no normals
  std::vector<Vec3f> true_points;  // the same samples before the noise
  std::vector<Vec3f> true_normals;
};

inline Sample sampled(const TopoDS_Shape& shape, double noise_share, uint64_t seed = 1) {
  const cad::GroundTruth gt = cad::extractGroundTruth(shape);
  const cad::PoissonPoints poisson = cad::poissonDiskPoints(gt, 10000, seed);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise_share * kCanonicalDiagonal);
  Sample s;
  for (size_t i = 0; i < poisson.samples.size(); ++i) {
    const Vec3d jitter(gauss(rng), gauss(rng), gauss(rng));
    s.bare.points.push_back((poisson.samples.points[i] + (noise_share > 0 ? jitter : Vec3d::Zero())).cast<float>());
    s.true_points.push_back(poisson.samples.points[i].cast<float>());
    s.true_normals.push_back(poisson.samples.normals[i].cast<float>());
  }
  return s;
}

}  // namespace nvd::test
