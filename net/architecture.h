#pragma once
// The NVD-Net U-Net shape (the authors' U_Net_3D with v_pool_first=False, with_bn=True):
// a 1x1x1 stem, `depth` residual encoder blocks each followed by a 2x max-pool, a mirrored
// decoder (nearest 2x upsample -> conv3 -> ReLU, concatenation with the matching pooled
// encoder output, residual block) and a 1x1x1 head producing logits.
#include <string>

namespace nvd::net {

// Edge of the cubic input patch the inference driver and every backend work on.
constexpr int kPatchSize = 32;
constexpr int kPatchVoxels = kPatchSize * kPatchSize * kPatchSize;

struct UNetArchitecture {
  int input_channels = 4;   // d, gx, gy, gz
  int base_width = 16;      // channels after the stem; the paper's value is 16
  int depth = 4;            // encoder levels; level i has base_width * 2^(i+1) channels
  int output_channels = 1;  // boundary logit

  // Channels at encoder level `level` (0 = the stem output, `depth` = the coarsest).
  int levelChannels(int level) const { return base_width << level; }
  // Smallest spatial edge the network accepts is 2^depth; inputs must be multiples of it.
  int spatialDivisor() const { return 1 << depth; }

  bool operator==(const UNetArchitecture& o) const {
    return input_channels == o.input_channels && base_width == o.base_width && depth == o.depth &&
           output_channels == o.output_channels;
  }
  bool operator!=(const UNetArchitecture& o) const { return !(*this == o); }

  // "in=4 base=16 depth=4 out=1", used in error messages and reports.
  std::string describe() const;
  // Throws nvd::Error naming `context` when a field is outside what the code supports.
  void validate(const std::string& context) const;
};

// The paper's network: 4 -> 16, depth 4, 1 output (6,467,409 trainable parameters).
inline UNetArchitecture paperArchitecture() { return UNetArchitecture{}; }

}  // namespace nvd::net
