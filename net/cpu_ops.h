#pragma once
// Plain C++ reference of every network op. Layout: one sample at a time, NCDHW float
// without the N, i.e. a tensor [C][D][H][W] in C order (index ((c*D + d)*H + h)*W + w).
// For a patch cut from a Grid3 (index [i][j][k]), D runs along x (i), H along y (j) and
// W along z (k). Written for clarity; conv3d parallelises over output channels with TBB.
#include <vector>

#include "net/folded.h"

namespace nvd::net {

struct Volume {
  int channels = 0, depth = 0, height = 0, width = 0;
  std::vector<float> data;

  Volume() = default;
  Volume(int c, int d, int h, int w) : channels(c), depth(d), height(h), width(w), data(size_t(c) * d * h * w, 0.f) {}
  size_t voxels() const { return size_t(depth) * height * width; }
  size_t index(int c, int d, int h, int w) const { return ((size_t(c) * depth + d) * height + h) * width + w; }
  float& at(int c, int d, int h, int w) { return data[index(c, d, h, w)]; }
  float at(int c, int d, int h, int w) const { return data[index(c, d, h, w)]; }
  float* channel(int c) { return data.data() + size_t(c) * voxels(); }
  const float* channel(int c) const { return data.data() + size_t(c) * voxels(); }
};

enum class Activation { None, ReLU };

// Cross-correlation as PyTorch's Conv3d (stride 1, zero padding kernel/2, kernel 1 or 3):
//   out[o][p] = act( bias[o] + sum_{i,t} W[o][i][t] * in[i][p + t - kernel/2] ) + residual[o][p]
// `residual` (optional, same shape as the output) is added after the activation, which is
// how the authors' residual block combines its two convs.
Volume conv3d(const Volume& input, const ConvLayer& layer, Activation activation,
              const Volume* residual = nullptr);

Volume maxPool2(const Volume& input);          // 2x2x2 window, stride 2; even edges only
Volume upsampleNearest2(const Volume& input);  // out[c][d][h][w] = in[c][d/2][h/2][w/2]
Volume concatChannels(const Volume& first, const Volume& second);  // first's channels, then second's
float sigmoid(float logit);

// Whole network on one sample: input [in_channels][S][S][S] (S a multiple of 2^depth),
// returns the logits [output_channels][S][S][S].
Volume unetForward(const FoldedUNet& net, const Volume& input);

}  // namespace nvd::net
