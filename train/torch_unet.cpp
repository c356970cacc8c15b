#include "train/torch_unet.h"

#include <cstring>
#include <map>

#include "core/error.h"

namespace nvd::train {

namespace tnn = torch::nn;

namespace {

tnn::Sequential convBnRelu(int in_channels, int out_channels) {
  return tnn::Sequential(tnn::Conv3d(tnn::Conv3dOptions(in_channels, out_channels, 3).padding(1).bias(true)),
                         tnn::BatchNorm3d(out_channels), tnn::ReLU());
}

// Every tensor the weight format holds, by its name: parameters and BN running statistics.
std::map<std::string, torch::Tensor> formatTensors(const UNet3DImpl& model) {
  std::map<std::string, torch::Tensor> tensors;
  for (const auto& p : model.named_parameters()) tensors.emplace(p.key(), p.value());
  for (const auto& b : model.named_buffers())
    if (b.key().find("num_batches_tracked") == std::string::npos) tensors.emplace(b.key(), b.value());
  return tensors;
}

}  // namespace

ConvBlockImpl::ConvBlockImpl(int in_channels, int out_channels) {
  conv1 = register_module("conv1", convBnRelu(in_channels, out_channels));
  conv2 = register_module("conv2", convBnRelu(out_channels, out_channels));
}

torch::Tensor ConvBlockImpl::forward(torch::Tensor x) {
  x = conv1->forward(x);
  return conv2->forward(x) + x;
}

UpConvImpl::UpConvImpl(int in_channels, int out_channels) {
  up = register_module(
      "up",
      tnn::Sequential(
          tnn::Upsample(tnn::UpsampleOptions().scale_factor(std::vector<double>{2.0, 2.0, 2.0}).mode(torch::kNearest)),
          tnn::Conv3d(tnn::Conv3dOptions(in_channels, out_channels, 3).padding(1).bias(true)), tnn::ReLU()));
}

torch::Tensor UpConvImpl::forward(torch::Tensor x) { return up->forward(x); }

UNet3DImpl::UNet3DImpl(const net::UNetArchitecture& arch) : architecture(arch) {
  architecture.validate("torch U-Net");
  // Registration order is the state_dict order of the authors' module (and of our format).
  conv = register_module("conv", tnn::ModuleList());
  up = register_module("up", tnn::ModuleList());
  up_conv = register_module("up_conv", tnn::ModuleList());
  for (int i = 0; i < arch.depth; ++i) {
    const int c = arch.levelChannels(i);
    conv->push_back(ConvBlock(c, 2 * c));
    up->push_back(UpConv(2 * c, c));
    up_conv->push_back(ConvBlock(2 * c, c));
  }
  conv1 = register_module(
      "conv1", tnn::Sequential(tnn::Conv3d(tnn::Conv3dOptions(arch.input_channels, arch.base_width, 1).bias(true)),
                               tnn::BatchNorm3d(arch.base_width), tnn::ReLU()));
  Conv_1x1 =
      register_module("Conv_1x1", tnn::Conv3d(tnn::Conv3dOptions(arch.base_width, arch.output_channels, 1).bias(true)));
}

torch::Tensor UNet3DImpl::forward(torch::Tensor input) {
  // The skips are the stem output and the pooled encoder outputs.
  std::vector<torch::Tensor> levels{conv1->forward(input)};
  for (int i = 0; i < architecture.depth; ++i)
    levels.push_back(torch::max_pool3d(conv[size_t(i)]->as<ConvBlockImpl>()->forward(levels.back()), 2, 2));
  torch::Tensor u = levels.back();
  for (int i = architecture.depth - 1; i >= 0; --i) {
    u = up[size_t(i)]->as<UpConvImpl>()->forward(u);
    u = up_conv[size_t(i)]->as<ConvBlockImpl>()->forward(torch::cat({u, levels[size_t(i)]}, 1));
  }
  return Conv_1x1->forward(u);
}

void loadUNetWeights(UNet3D& model, const net::UNetWeights& weights) {
  if (weights.architecture != model->architecture)
    throw Error("torch U-Net: weights are for " + weights.architecture.describe() + ", the model is " +
                model->architecture.describe());
  std::map<std::string, torch::Tensor> targets = formatTensors(*model);
  if (targets.size() != weights.tensors.size())
    throw Error("torch U-Net: the weights hold " + std::to_string(weights.tensors.size()) + " tensors, the model has " +
                std::to_string(targets.size()));
  torch::NoGradGuard no_grad;
  for (auto& [name, target] : targets) {
    const net::Tensor& source = weights.get(name);
    if (std::vector<int64_t>(target.sizes().begin(), target.sizes().end()) != source.shape)
      throw Error("torch U-Net: tensor " + name + " has a different shape in torch");
    target.copy_(torch::from_blob(const_cast<float*>(source.values.data()), target.sizes(), torch::kFloat32));
  }
}

net::UNetWeights saveUNetWeights(const UNet3D& model) {
  const std::map<std::string, torch::Tensor> sources = formatTensors(*model);
  net::UNetWeights weights;
  weights.architecture = model->architecture;
  for (const net::TensorSpec& spec : net::expectedTensors(weights.architecture)) {
    auto found = sources.find(spec.name);
    if (found == sources.end()) throw Error("torch U-Net: the model has no tensor " + spec.name);
    const torch::Tensor values = found->second.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    if (std::vector<int64_t>(values.sizes().begin(), values.sizes().end()) != spec.shape)
      throw Error("torch U-Net: tensor " + spec.name + " has a different shape in torch");
    net::Tensor tensor{spec.name, spec.shape, std::vector<float>(size_t(values.numel()))};
    std::memcpy(tensor.values.data(), values.data_ptr<float>(), tensor.values.size() * sizeof(float));
    weights.tensors.push_back(std::move(tensor));
  }
  return weights;
}

}  // namespace nvd::train
