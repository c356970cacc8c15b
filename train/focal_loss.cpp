#include "train/focal_loss.h"

namespace nvd::train {

torch::Tensor focalLossPerVoxel(const torch::Tensor& logits, const torch::Tensor& targets, double alpha, double gamma) {
  // z_t = z for positives, -z for negatives: then p_t = sigmoid(z_t) and 1 - p_t = sigmoid(-z_t).
  const torch::Tensor signed_logits = logits * (2.0 * targets - 1.0);
  const torch::Tensor log_pt = torch::log_sigmoid(signed_logits);
  const torch::Tensor one_minus_pt = torch::sigmoid(-signed_logits);
  const torch::Tensor alpha_t = alpha * targets + (1.0 - alpha) * (1.0 - targets);
  return -alpha_t * one_minus_pt.pow(gamma) * log_pt;
}

torch::Tensor bandFocalLoss(const torch::Tensor& logits, const torch::Tensor& targets, const torch::Tensor& band,
                            double alpha, double gamma) {
  const torch::Tensor band_voxels = band.sum();
  return (focalLossPerVoxel(logits, targets, alpha, gamma) * band).sum() / band_voxels.clamp_min(1.0);
}

}  // namespace nvd::train
