// The authors' U_Net_3D rebuilt with libtorch modules (real BatchNorm3d in eval mode, so the
// comparison also checks our BN folding), registered as the "torch" runner of `nvd-bench
// unet`. Module names mirror the PyTorch ones, so every parameter is loaded by its state_dict
// name from net::UNetWeights. Only compiled when libtorch is found (bench/CMakeLists.txt).
#include <torch/torch.h>

#include <cstring>

#include "bench/unet_runners.h"
#include "core/error.h"

namespace nvd::bench {

namespace {

namespace tnn = torch::nn;

tnn::Sequential convBnRelu(int in, int out) {
  return tnn::Sequential(tnn::Conv3d(tnn::Conv3dOptions(in, out, 3).padding(1).bias(true)), tnn::BatchNorm3d(out),
                         tnn::ReLU());
}

struct ConvBlockImpl : tnn::Module {
  tnn::Sequential conv1{nullptr}, conv2{nullptr};
  ConvBlockImpl(int in, int out) {
    conv1 = register_module("conv1", convBnRelu(in, out));
    conv2 = register_module("conv2", convBnRelu(out, out));
  }
  torch::Tensor forward(torch::Tensor x) {
    x = conv1->forward(x);
    return conv2->forward(x) + x;
  }
};
TORCH_MODULE(ConvBlock);

struct UpConvImpl : tnn::Module {
  tnn::Sequential up{nullptr};
  UpConvImpl(int in, int out) {
    up = register_module(
        "up", tnn::Sequential(tnn::Upsample(tnn::UpsampleOptions()
                                                .scale_factor(std::vector<double>{2.0, 2.0, 2.0})
                                                .mode(torch::kNearest)),
                              tnn::Conv3d(tnn::Conv3dOptions(in, out, 3).padding(1).bias(true)), tnn::ReLU()));
  }
  torch::Tensor forward(torch::Tensor x) { return up->forward(x); }
};
TORCH_MODULE(UpConv);

struct UNet3DImpl : tnn::Module {
  tnn::ModuleList conv, up, up_conv;
  tnn::Sequential conv1{nullptr};
  tnn::Conv3d Conv_1x1{nullptr};
  int depth;

  explicit UNet3DImpl(const net::UNetArchitecture& arch) : depth(arch.depth) {
    conv = register_module("conv", tnn::ModuleList());
    up = register_module("up", tnn::ModuleList());
    up_conv = register_module("up_conv", tnn::ModuleList());
    for (int i = 0; i < depth; ++i) {
      const int c = arch.levelChannels(i);
      conv->push_back(ConvBlock(c, 2 * c));
      up->push_back(UpConv(2 * c, c));
      up_conv->push_back(ConvBlock(2 * c, c));
    }
    conv1 = register_module(
        "conv1", tnn::Sequential(tnn::Conv3d(tnn::Conv3dOptions(arch.input_channels, arch.base_width, 1).bias(true)),
                                 tnn::BatchNorm3d(arch.base_width), tnn::ReLU()));
    Conv_1x1 = register_module("Conv_1x1",
                               tnn::Conv3d(tnn::Conv3dOptions(arch.base_width, arch.output_channels, 1).bias(true)));
  }

  torch::Tensor forward(torch::Tensor input) {
    std::vector<torch::Tensor> x{conv1->forward(input)};
    for (int i = 0; i < depth; ++i)
      x.push_back(torch::max_pool3d(conv[size_t(i)]->as<ConvBlockImpl>()->forward(x.back()), 2, 2));
    torch::Tensor u = x.back();
    for (int i = depth - 1; i >= 0; --i) {
      u = up[size_t(i)]->as<UpConvImpl>()->forward(u);
      u = up_conv[size_t(i)]->as<ConvBlockImpl>()->forward(torch::cat({u, x[size_t(i)]}, 1));
    }
    return Conv_1x1->forward(u);
  }
};
TORCH_MODULE(UNet3D);

void copyInto(torch::Tensor target, const net::Tensor& source) {
  std::vector<int64_t> shape(target.sizes().begin(), target.sizes().end());
  if (shape != source.shape) throw Error("torch U-Net: tensor " + source.name + " has a different shape in torch");
  std::memcpy(target.data_ptr<float>(), source.values.data(), source.values.size() * sizeof(float));
}

class TorchBackend : public net::UNetBackend {
 public:
  TorchBackend(const net::UNetWeights& weights, int threads)
      : architecture_(weights.architecture), threads_(threads), module_(weights.architecture) {
    torch::set_num_threads(threads);
    torch::NoGradGuard no_grad;
    size_t loaded = 0;
    for (auto& p : module_->named_parameters()) copyInto(p.value(), weights.get(p.key())), ++loaded;
    for (auto& b : module_->named_buffers()) {
      if (b.key().find("num_batches_tracked") != std::string::npos) continue;
      copyInto(b.value(), weights.get(b.key()));
      ++loaded;
    }
    if (loaded != weights.tensors.size())
      throw Error("torch U-Net: loaded " + std::to_string(loaded) + " tensors, the weights hold " +
                  std::to_string(weights.tensors.size()));
    module_->eval();
  }
  std::string name() const override { return "torch"; }
  std::string device() const override {
    return std::string("libtorch ") + TORCH_VERSION + " CPU, " + std::to_string(torch::get_num_threads()) + " threads";
  }
  const net::UNetArchitecture& architecture() const override { return architecture_; }
  void forward(const float* patches, int count, float* logits) override {
    torch::NoGradGuard no_grad;
    const int64_t s = net::kPatchSize;
    torch::Tensor input =
        torch::from_blob(const_cast<float*>(patches), {count, architecture_.input_channels, s, s, s}, torch::kFloat32);
    torch::Tensor out = module_->forward(input).contiguous();
    std::memcpy(logits, out.data_ptr<float>(), size_t(out.numel()) * sizeof(float));
  }

 private:
  net::UNetArchitecture architecture_;
  int threads_;
  UNet3D module_;
};

const UNetRunnerRegistrar torch_runner({"torch", [](const UNetRunnerContext& ctx, std::string&) {
                                          return std::unique_ptr<net::UNetBackend>(
                                              std::make_unique<TorchBackend>(ctx.weights, ctx.threads));
                                        }});

}  // namespace

}  // namespace nvd::bench
