#include "normals/estimate_noise.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/kd_tree.h"
#include "normals/local_quadric.h"

namespace nvd::normals {

namespace {

// The inverse of P(|Z| <= z) for a standard normal Z, by bisection on erf.
double absoluteNormalQuantile(double q) {
  double lo = 0, hi = 10;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erf(mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Residuals {
  std::vector<double> heights;  // |residual| of each sampled point against its neighbours' quadric
  double median_radius = 0;     // of the sampled neighbourhoods
};

// The k nearest neighbours of point i; with normals, only those whose normal agrees with its
// own in sign (from the 2k nearest): the two sides of a wall thinner than the neighbourhood
// face apart, and one quadric between them would read half the wall as noise (a 1.5-voxel
// spherical shell read 0.095, six times its thickness).
std::vector<std::pair<float, int>> sameSideNeighbours(const PointCloud& cloud, const KdTree& tree, size_t i, int k) {
  if (!cloud.hasNormals()) return tree.nearestK(cloud.points[i], k, int(i));
  auto nb = tree.nearestK(cloud.points[i], 2 * k, int(i));
  const Vec3f& n = cloud.normals[i];
  nb.erase(std::remove_if(nb.begin(), nb.end(), [&](const auto& e) { return cloud.normals[e.second].dot(n) < 0; }),
           nb.end());
  if (int(nb.size()) > k) nb.resize(size_t(k));
  return nb;
}

Residuals quadricResiduals(const PointCloud& cloud, const KdTree& tree, int k, size_t samples) {
  Residuals out;
  std::vector<double> radii;
  samples = std::min(cloud.size(), samples);
  for (size_t s = 0; s < samples; ++s) {
    const size_t i = s * cloud.size() / samples;
    const auto nb = sameSideNeighbours(cloud, tree, i, k);
    if (int(nb.size()) < k) continue;
    Vec3d mean = Vec3d::Zero();
    for (const auto& [d2, j] : nb) mean += cloud.points[j].cast<double>();
    mean /= double(nb.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& [d2, j] : nb) {
      const Vec3d d = cloud.points[j].cast<double>() - mean;
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    std::vector<int> members;
    members.reserve(nb.size());
    for (const auto& [d2, j] : nb) members.push_back(j);
    // The frame's columns: normal, then tangents.
    const std::optional<HeightQuadric> quadric = fitHeightQuadric(cloud.points, members, mean, eig.eigenvectors());
    if (!quadric) continue;
    const double residual = quadric->residual(cloud.points[i].cast<double>());
    if (!std::isfinite(residual)) continue;
    out.heights.push_back(std::abs(residual));
    radii.push_back(std::sqrt(double(nb.back().first)));
  }
  if (!radii.empty()) {
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    out.median_radius = radii[radii.size() / 2];
  }
  return out;
}

// sigma from the residuals' quantile; the neighbours' own noise also enters the quadric: with
// 6 coefficients over k points the prediction's variance is about 6/k of sigma^2.
double sigmaOf(Residuals& r, int k, double quantile) {
  if (r.heights.empty()) return 0.0;
  const size_t at = std::min(r.heights.size() - 1, size_t(quantile * double(r.heights.size())));
  std::nth_element(r.heights.begin(), r.heights.begin() + at, r.heights.end());
  return r.heights[at] / absoluteNormalQuantile(quantile) / std::sqrt(1.0 + 6.0 / double(k));
}

}  // namespace

double estimateNoise(const PointCloud& cloud, const NoiseOptions& o) {
  int k = o.neighbours;
  if (cloud.size() < size_t(k) + 1) return 0.0;
  const KdTree tree(cloud.points);
  Residuals residuals = quadricResiduals(cloud, tree, k, o.samples);
  double sigma = sigmaOf(residuals, k, o.quantile);
  while (2 * k <= o.max_neighbours && cloud.size() >= size_t(2 * k) + 1 && residuals.median_radius < o.radius_sigmas * sigma) {
    k *= 2;
    residuals = quadricResiduals(cloud, tree, k, o.samples);
    sigma = sigmaOf(residuals, k, o.quantile);
  }
  return sigma;
}

}  // namespace nvd::normals
