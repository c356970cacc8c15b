#include "net/folded.h"

#include <cmath>

namespace nvd::net {

namespace {

ConvLayer plainConv(const UNetWeights& weights, const std::string& prefix) {
  const Tensor& w = weights.get(prefix + ".weight");
  const Tensor& b = weights.get(prefix + ".bias");
  ConvLayer layer;
  layer.name = prefix;
  layer.out_channels = int(w.shape[0]);
  layer.in_channels = int(w.shape[1]);
  layer.kernel = int(w.shape[2]);
  layer.weight = w.values;
  layer.bias = b.values;
  return layer;
}

// Eval-mode BN after a conv is a per-output-channel affine map y = s*x + t with
// s = gamma/sqrt(var+eps) and t = beta - s*mean; it commutes into the conv's weights and bias.
ConvLayer convWithBatchNorm(const UNetWeights& weights, const std::string& conv_prefix,
                            const std::string& bn_prefix) {
  ConvLayer layer = plainConv(weights, conv_prefix);
  const std::vector<float>& gamma = weights.get(bn_prefix + ".weight").values;
  const std::vector<float>& beta = weights.get(bn_prefix + ".bias").values;
  const std::vector<float>& mean = weights.get(bn_prefix + ".running_mean").values;
  const std::vector<float>& var = weights.get(bn_prefix + ".running_var").values;
  const size_t per_output = layer.weight.size() / size_t(layer.out_channels);
  for (int o = 0; o < layer.out_channels; ++o) {
    const double scale = double(gamma[o]) / std::sqrt(double(var[o]) + double(kBatchNormEpsilon));
    for (size_t j = 0; j < per_output; ++j) {
      float& w = layer.weight[size_t(o) * per_output + j];
      w = float(double(w) * scale);
    }
    layer.bias[o] = float(scale * (double(layer.bias[o]) - double(mean[o])) + double(beta[o]));
  }
  return layer;
}

ResidualBlock block(const UNetWeights& weights, const std::string& prefix) {
  return {convWithBatchNorm(weights, prefix + ".conv1.0", prefix + ".conv1.1"),
          convWithBatchNorm(weights, prefix + ".conv2.0", prefix + ".conv2.1")};
}

}  // namespace

FoldedUNet foldBatchNorm(const UNetWeights& weights) {
  const UNetArchitecture& arch = weights.architecture;
  arch.validate("network weights");
  FoldedUNet net;
  net.architecture = arch;
  net.stem = convWithBatchNorm(weights, "conv1.0", "conv1.1");
  for (int i = 0; i < arch.depth; ++i) {
    const std::string level = std::to_string(i);
    net.encoder.push_back(block(weights, "conv." + level));
    net.up.push_back(plainConv(weights, "up." + level + ".up.1"));
    net.decoder.push_back(block(weights, "up_conv." + level));
  }
  net.head = plainConv(weights, "Conv_1x1");
  return net;
}

}  // namespace nvd::net
