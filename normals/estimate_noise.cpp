#include "normals/estimate_noise.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/kd_tree.h"

namespace nvd::normals {

double estimateNoise(const PointCloud& cloud, int k) {
  if (cloud.size() < size_t(k) + 1) return 0.0;
  const KdTree tree(cloud.points);
  const size_t samples = std::min<size_t>(cloud.size(), 2000);
  std::vector<double> residuals;
  residuals.reserve(samples);
  for (size_t s = 0; s < samples; ++s) {
    const size_t i = s * cloud.size() / samples;
    const auto nb = tree.nearestK(cloud.points[i], k, int(i));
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
    const Eigen::Matrix3d frame = eig.eigenvectors();  // columns: normal, then tangents
    Eigen::MatrixXd A(nb.size(), 6);
    Eigen::VectorXd h(nb.size());
    for (size_t r = 0; r < nb.size(); ++r) {
      const Vec3d q = frame.transpose() * (cloud.points[nb[r].second].cast<double>() - mean);
      A.row(r) << q[1] * q[1], q[1] * q[2], q[2] * q[2], q[1], q[2], 1.0;
      h[r] = q[0];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(h);
    const Vec3d q = frame.transpose() * (cloud.points[i].cast<double>() - mean);
    const double predicted = c[0] * q[1] * q[1] + c[1] * q[1] * q[2] + c[2] * q[2] * q[2] + c[3] * q[1] + c[4] * q[2] + c[5];
    if (std::isfinite(predicted)) residuals.push_back(std::abs(q[0] - predicted));
  }
  if (residuals.empty()) return 0.0;
  std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
  // The neighbours' own noise also enters the quadric: with 6 coefficients over k points the
  // prediction's variance is about 6/k of sigma^2.
  return 1.4826 * residuals[residuals.size() / 2] / std::sqrt(1.0 + 6.0 / double(k));
}

}  // namespace nvd::normals
