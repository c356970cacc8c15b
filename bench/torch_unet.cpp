// The "torch" runner of `nvd-bench unet`: the authors' U_Net_3D as libtorch modules (the
// trainer's own definition, train/torch_unet.h) with real BatchNorm3d in eval mode, so the
// comparison also checks our BN folding. Only compiled when libtorch is found
// (bench/CMakeLists.txt: when the trainer library nvd_train_torch exists).
#include "train/torch_unet.h"

#include <torch/torch.h>

#include <cstring>

#include "bench/unet_runners.h"

namespace nvd::bench {

namespace {

class TorchBackend : public net::UNetBackend {
 public:
  TorchBackend(const net::UNetWeights& weights, int threads)
      : architecture_(weights.architecture), module_(weights.architecture) {
    torch::set_num_threads(threads);
    train::loadUNetWeights(module_, weights);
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
  train::UNet3D module_;
};

const UNetRunnerRegistrar torch_runner({"torch", [](const UNetRunnerContext& ctx, std::string&) {
                                          return std::unique_ptr<net::UNetBackend>(
                                              std::make_unique<TorchBackend>(ctx.weights, ctx.threads));
                                        }});

}  // namespace

}  // namespace nvd::bench
