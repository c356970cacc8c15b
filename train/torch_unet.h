#pragma once
// The authors' U_Net_3D as libtorch modules: one definition for the trainer (`nvd-train`)
// and the libtorch runner of `nvd-bench unet`. Submodules are registered under the PyTorch
// names, so named_parameters()/named_buffers() keys are exactly the tensor names of nvd's
// weight format (net/weights.h, weights/FORMAT.md) and weights move between the two by name.
// Built only when libtorch is found (library nvd_train_torch).
#include <torch/torch.h>

#include "net/architecture.h"
#include "net/weights.h"

namespace nvd::train {

// conv3-BN-ReLU -> y1; conv3-BN-ReLU(y1) + y1 (the residual is added after the second ReLU).
struct ConvBlockImpl : torch::nn::Module {
  ConvBlockImpl(int in_channels, int out_channels);
  torch::Tensor forward(torch::Tensor x);

  torch::nn::Sequential conv1{nullptr}, conv2{nullptr};
};
TORCH_MODULE(ConvBlock);

// Nearest 2x upsample -> conv3 -> ReLU (no BN, as in the authors' code).
struct UpConvImpl : torch::nn::Module {
  UpConvImpl(int in_channels, int out_channels);
  torch::Tensor forward(torch::Tensor x);

  torch::nn::Sequential up{nullptr};
};
TORCH_MODULE(UpConv);

// Logits out; the sigmoid is applied by the loss and at inference.
struct UNet3DImpl : torch::nn::Module {
  explicit UNet3DImpl(const net::UNetArchitecture& architecture);
  torch::Tensor forward(torch::Tensor input);  // (N, in, 32, 32, 32) -> (N, out, 32, 32, 32)

  net::UNetArchitecture architecture;
  torch::nn::ModuleList conv, up, up_conv;
  torch::nn::Sequential conv1{nullptr};
  torch::nn::Conv3d Conv_1x1{nullptr};
};
TORCH_MODULE(UNet3D);

// Copies every parameter and BN running statistic of `weights` into `model` (num_batches_tracked
// is not part of the weight format and is left alone). Throws nvd::Error when the architectures
// differ or a tensor is missing or has another shape.
void loadUNetWeights(UNet3D& model, const net::UNetWeights& weights);
// The model's parameters and running statistics in nvd's weight format (expectedTensors order).
// The running statistics are what eval mode uses, so the result is the eval-mode network.
net::UNetWeights saveUNetWeights(const UNet3D& model);

}  // namespace nvd::train
