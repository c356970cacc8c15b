#include "net/cpu_ops.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace nvd::net {

namespace {
// row[w] += weight * source[w + shift] wherever w + shift lies inside the row (zero padding).
// `__restrict` tells the compiler the two rows never overlap, so the loop vectorises cleanly.
void accumulateShiftedRow(float* __restrict row, const float* __restrict source, float weight, int shift, int width) {
  const int w_begin = std::max(0, -shift), w_end = std::min(width, width - shift);
  for (int w = w_begin; w < w_end; ++w) row[w] += weight * source[w + shift];
}
}  // namespace

Volume conv3d(const Volume& input, const ConvLayer& layer, Activation activation, const Volume* residual) {
  if (input.channels != layer.in_channels)
    throw Error("conv " + layer.name + ": input has " + std::to_string(input.channels) + " channels, layer expects " +
                std::to_string(layer.in_channels));
  if (layer.kernel != 1 && layer.kernel != 3)
    throw Error("conv " + layer.name + ": kernel " + std::to_string(layer.kernel) + " is not 1 or 3");
  const int D = input.depth, H = input.height, W = input.width;
  const int k = layer.kernel, pad = k / 2, taps = k * k * k;
  Volume out(layer.out_channels, D, H, W);
  if (residual && (residual->channels != out.channels || residual->depth != D || residual->height != H ||
                   residual->width != W))
    throw Error("conv " + layer.name + ": residual shape differs from the output");

  tbb::parallel_for(0, layer.out_channels, [&](int o) {
    std::vector<float> row(static_cast<size_t>(W));  // one output row, accumulated over every input channel and tap
    for (int d = 0; d < D; ++d) {
      for (int h = 0; h < H; ++h) {
        std::fill(row.begin(), row.end(), layer.bias[size_t(o)]);
        for (int i = 0; i < input.channels; ++i) {
          const float* kernel = layer.weight.data() + (size_t(o) * layer.in_channels + i) * taps;
          for (int kd = 0; kd < k; ++kd) {
            const int sd = d + kd - pad;
            if (sd < 0 || sd >= D) continue;  // zero padding
            for (int kh = 0; kh < k; ++kh) {
              const int sh = h + kh - pad;
              if (sh < 0 || sh >= H) continue;
              const float* source = input.channel(i) + (size_t(sd) * H + sh) * W;
              for (int kw = 0; kw < k; ++kw)
                accumulateShiftedRow(row.data(), source, kernel[(kd * k + kh) * k + kw], kw - pad, W);
            }
          }
        }
        float* dst = out.channel(o) + (size_t(d) * H + h) * W;
        const float* res = residual ? residual->channel(o) + (size_t(d) * H + h) * W : nullptr;
        for (int w = 0; w < W; ++w) {
          float v = row[size_t(w)];
          if (activation == Activation::ReLU) v = std::max(v, 0.f);
          if (res) v += res[w];
          dst[w] = v;
        }
      }
    }
  });
  return out;
}

Volume maxPool2(const Volume& input) {
  if (input.depth % 2 || input.height % 2 || input.width % 2)
    throw Error("max-pool 2x: spatial size " + std::to_string(input.depth) + "x" + std::to_string(input.height) + "x" +
                std::to_string(input.width) + " is not even");
  Volume out(input.channels, input.depth / 2, input.height / 2, input.width / 2);
  for (int c = 0; c < out.channels; ++c)
    for (int d = 0; d < out.depth; ++d)
      for (int h = 0; h < out.height; ++h)
        for (int w = 0; w < out.width; ++w) {
          float m = input.at(c, 2 * d, 2 * h, 2 * w);
          for (int dd = 0; dd < 2; ++dd)
            for (int hh = 0; hh < 2; ++hh)
              for (int ww = 0; ww < 2; ++ww) m = std::max(m, input.at(c, 2 * d + dd, 2 * h + hh, 2 * w + ww));
          out.at(c, d, h, w) = m;
        }
  return out;
}

Volume upsampleNearest2(const Volume& input) {
  Volume out(input.channels, input.depth * 2, input.height * 2, input.width * 2);
  for (int c = 0; c < out.channels; ++c)
    for (int d = 0; d < out.depth; ++d)
      for (int h = 0; h < out.height; ++h)
        for (int w = 0; w < out.width; ++w) out.at(c, d, h, w) = input.at(c, d / 2, h / 2, w / 2);
  return out;
}

Volume concatChannels(const Volume& first, const Volume& second) {
  if (first.depth != second.depth || first.height != second.height || first.width != second.width)
    throw Error("concat: spatial sizes differ");
  Volume out(first.channels + second.channels, first.depth, first.height, first.width);
  std::copy(first.data.begin(), first.data.end(), out.data.begin());
  std::copy(second.data.begin(), second.data.end(), out.data.begin() + std::ptrdiff_t(first.data.size()));
  return out;
}

float sigmoid(float logit) { return 1.f / (1.f + std::exp(-logit)); }

namespace {
// y1 = ReLU(conv1(x)); y = ReLU(conv2(y1)) + y1 (the authors add the residual after the ReLU).
Volume residualBlock(const ResidualBlock& block, const Volume& input) {
  const Volume first = conv3d(input, block.first, Activation::ReLU);
  return conv3d(first, block.second, Activation::ReLU, &first);
}
}  // namespace

Volume unetForward(const FoldedUNet& net, const Volume& input) {
  const UNetArchitecture& arch = net.architecture;
  const int divisor = arch.spatialDivisor();
  if (input.channels != arch.input_channels || input.depth % divisor || input.height % divisor ||
      input.width % divisor || input.voxels() == 0)
    throw Error("network input " + std::to_string(input.channels) + "x" + std::to_string(input.depth) + "x" +
                std::to_string(input.height) + "x" + std::to_string(input.width) + " does not fit architecture " +
                arch.describe() + " (channels must match, edges a multiple of " + std::to_string(divisor) + ")");
  // skips[0] is the stem output; skips[i+1] the pooled output of encoder block i.
  std::vector<Volume> skips;
  skips.push_back(conv3d(input, net.stem, Activation::ReLU));
  for (int i = 0; i < arch.depth; ++i) skips.push_back(maxPool2(residualBlock(net.encoder[size_t(i)], skips.back())));

  Volume x = skips.back();
  for (int i = arch.depth - 1; i >= 0; --i) {
    const Volume up = conv3d(upsampleNearest2(x), net.up[size_t(i)], Activation::ReLU);
    x = residualBlock(net.decoder[size_t(i)], concatChannels(up, skips[size_t(i)]));
  }
  return conv3d(x, net.head, Activation::None);
}

}  // namespace nvd::net
