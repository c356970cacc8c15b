#pragma once
// The training loss: torchvision's sigmoid_focal_loss (what the authors train with), here
// averaged over the band voxels only. Far from the surface the label carries no information
// the network can use (the fit only reads band nodes), and counting those voxels in the mean
// would make the loss mostly "predict 0 where d is large".
#include <torch/torch.h>

namespace nvd::train {

constexpr double kFocalAlpha = 0.75;  // weight of positives (boundary); negatives get 1 - alpha
constexpr double kFocalGamma = 2.0;

// Per voxel, with p = sigmoid(logit), p_t = p for targets 1 and 1 - p for targets 0:
//   FL = -alpha_t (1 - p_t)^gamma log(p_t),  alpha_t = alpha for targets 1, 1 - alpha for 0.
// Computed from log-sigmoid so large logits stay finite.
torch::Tensor focalLossPerVoxel(const torch::Tensor& logits, const torch::Tensor& targets, double alpha = kFocalAlpha,
                                double gamma = kFocalGamma);

// sum(FL * band) / sum(band); band is 1 on band voxels and 0 elsewhere (same shape as logits).
// A batch without band voxels gives 0 (and zero gradients).
torch::Tensor bandFocalLoss(const torch::Tensor& logits, const torch::Tensor& targets, const torch::Tensor& band,
                            double alpha = kFocalAlpha, double gamma = kFocalGamma);

}  // namespace nvd::train
