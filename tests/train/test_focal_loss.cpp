// The band focal loss against a hand computation of torchvision's sigmoid_focal_loss.
#include <gtest/gtest.h>

#include <cmath>

#include "train/focal_loss.h"

namespace nvd::train {
namespace {

// FL for one voxel, written out from the definition (p = 1 / (1 + e^-z)).
double handFocalLoss(double z, int target) {
  const double p = 1.0 / (1.0 + std::exp(-z));
  const double pt = target ? p : 1.0 - p;
  const double alpha_t = target ? 0.75 : 0.25;
  return -alpha_t * (1.0 - pt) * (1.0 - pt) * std::log(pt);
}

torch::Tensor values(std::vector<float> v) { return torch::tensor(v, torch::kFloat32); }

TEST(FocalLoss, MatchesHandComputationOverBandVoxels) {
  const std::vector<float> z{2.0f, -1.0f, 0.5f, -3.0f, 4.0f};
  const std::vector<int> t{1, 1, 0, 0, 1};
  const std::vector<float> band{1, 1, 1, 1, 0};  // the last voxel is outside the band
  const torch::Tensor per_voxel = focalLossPerVoxel(values(z), values({1, 1, 0, 0, 1}));
  double expected_sum = 0.0;
  for (size_t v = 0; v < z.size(); ++v) {
    EXPECT_NEAR(per_voxel[int64_t(v)].item<double>(), handFocalLoss(z[v], t[v]), 1e-7) << v;
    expected_sum += band[v] * handFocalLoss(z[v], t[v]);
  }
  // Two values worked by hand: z=2, t=1: p=0.880797, 0.75 * 0.119203^2 * 0.126928 = 0.00135267;
  // z=-1, t=1: p=0.268941, 0.75 * 0.731059^2 * 1.313262 = 0.526401.
  EXPECT_NEAR(per_voxel[0].item<double>(), 0.00135267, 1e-8);
  EXPECT_NEAR(per_voxel[1].item<double>(), 0.526401, 1e-6);
  const double loss = bandFocalLoss(values(z), values({1, 1, 0, 0, 1}), values(band)).item<double>();
  EXPECT_NEAR(loss, expected_sum / 4.0, 1e-7);
}

TEST(FocalLoss, StaysFiniteForLargeLogits) {
  const torch::Tensor per_voxel = focalLossPerVoxel(values({100.f, -100.f, 100.f, -100.f}), values({0, 0, 1, 1}));
  EXPECT_NEAR(per_voxel[0].item<double>(), 0.25 * 100.0, 1e-3);  // confidently wrong: log term ~ -z
  EXPECT_NEAR(per_voxel[1].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(per_voxel[2].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(per_voxel[3].item<double>(), 0.75 * 100.0, 1e-3);
}

TEST(FocalLoss, VoxelsOutsideTheBandGetNoGradient) {
  torch::Tensor z = values({0.3f, -0.7f, 1.1f}).requires_grad_(true);
  bandFocalLoss(z, values({1, 0, 1}), values({1, 0, 1})).backward();
  EXPECT_NE(z.grad()[0].item<float>(), 0.f);
  EXPECT_EQ(z.grad()[1].item<float>(), 0.f);
  EXPECT_NE(z.grad()[2].item<float>(), 0.f);
}

TEST(FocalLoss, NoBandVoxelGivesZero) {
  EXPECT_EQ(bandFocalLoss(values({0.3f, -2.f}), values({1, 0}), values({0, 0})).item<double>(), 0.0);
}

}  // namespace
}  // namespace nvd::train
