#pragma once
// The network ready to run: every eval-mode batch-norm folded into the conv before it,
//   s = gamma / sqrt(running_var + 1e-5),  W' = s * W,  b' = s * (b - running_mean) + beta,
// so each layer is a plain conv with bias. Every backend (CPU reference, Vulkan, torch in
// the bench) consumes this same structure.
#include <string>
#include <vector>

#include "net/architecture.h"
#include "net/weights.h"

namespace nvd::net {

constexpr float kBatchNormEpsilon = 1e-5f;

struct ConvLayer {
  std::string name;  // state_dict prefix of the conv, e.g. "conv.0.conv1.0"
  int in_channels = 0;
  int out_channels = 0;
  int kernel = 1;              // 1 or 3 (padding kernel/2, zero padding)
  std::vector<float> weight;   // [out][in][kernel^3], kd-major then kh then kw
  std::vector<float> bias;     // [out]
};

// conv3-BN-ReLU -> y1; conv3-BN-ReLU(y1) + y1.
struct ResidualBlock {
  ConvLayer first;
  ConvLayer second;
};

struct FoldedUNet {
  UNetArchitecture architecture;
  ConvLayer stem;                      // 1x1x1, followed by ReLU
  std::vector<ResidualBlock> encoder;  // [depth], level i: base*2^i -> base*2^(i+1)
  std::vector<ConvLayer> up;           // [depth], up[i]: base*2^(i+1) -> base*2^i, ReLU
  std::vector<ResidualBlock> decoder;  // [depth], decoder[i]: base*2^(i+1) -> base*2^i
  ConvLayer head;                      // 1x1x1, no activation (logits)
};

FoldedUNet foldBatchNorm(const UNetWeights& weights);

}  // namespace nvd::net
