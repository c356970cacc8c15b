#pragma once
// The network parameters as the authors' PyTorch state_dict holds them (unfolded: conv
// weight/bias plus eval-mode batch-norm gamma/beta/running mean/running variance), and the
// flat binary weight file described in weights/FORMAT.md.
//
// Tensor names are the U_Net_3D state_dict keys without the "model.encoder." prefix:
//   conv1.0.{weight,bias}                 stem 1x1x1 conv          [B, Cin, 1,1,1]
//   conv1.1.{weight,bias,running_mean,running_var}   stem BN       [B]
//   conv.<i>.conv1.0.*, conv.<i>.conv1.1.*, conv.<i>.conv2.0.*, conv.<i>.conv2.1.*
//                                         encoder block i (B*2^i -> B*2^(i+1))
//   up.<i>.up.1.{weight,bias}             decoder up-conv i (B*2^(i+1) -> B*2^i), no BN
//   up_conv.<i>.conv1.*, up_conv.<i>.conv2.*   decoder block i (B*2^(i+1) -> B*2^i)
//   Conv_1x1.{weight,bias}                head 1x1x1 conv          [Cout, B, 1,1,1]
// Conv weights are [out, in, kd, kh, kw] in C order, exactly PyTorch's layout.
#include <cstdint>
#include <string>
#include <vector>

#include "net/architecture.h"

namespace nvd::net {

struct Tensor {
  std::string name;
  std::vector<int64_t> shape;
  std::vector<float> values;  // C order
  int64_t elementCount() const;
};

// Name and shape of one expected tensor, in state_dict (module registration) order.
struct TensorSpec {
  std::string name;
  std::vector<int64_t> shape;
};
std::vector<TensorSpec> expectedTensors(const UNetArchitecture& arch);
int64_t trainableParameterCount(const UNetArchitecture& arch);  // excludes BN running stats

struct UNetWeights {
  UNetArchitecture architecture;
  std::vector<Tensor> tensors;  // expectedTensors(architecture) order

  const Tensor& get(const std::string& name) const;  // throws nvd::Error when absent
  Tensor& get(const std::string& name);
};

// Deterministic initialisation for tests and benchmarks: conv weights He-uniform
// (bound sqrt(6/fan_in), keeps activations O(1) through the ReLUs), biases U(-0.1, 0.1),
// BN gamma U(0.8,1.2), beta U(-0.1,0.1), running mean U(-0.1,0.1), running var U(0.5,1.5)
// so that folding is never the identity. The generator is our own (splitmix64), so the
// values are the same on every platform.
UNetWeights randomUNetWeights(const UNetArchitecture& arch, uint64_t seed);

// File I/O (weights/FORMAT.md). readUNetWeights checks magic, version, architecture
// fields, the tensor table against the architecture, the file size, the FNV-1a 64
// checksum of the data and that every value is finite; each failure is a distinct one-line
// nvd::Error naming the file. `expected`, when given, must equal the file's architecture.
void writeUNetWeights(const std::string& path, const UNetWeights& weights);
UNetWeights readUNetWeights(const std::string& path);
UNetWeights readUNetWeights(const std::string& path, const UNetArchitecture& expected);

// FNV-1a 64 over raw bytes (the checksum the file format uses).
uint64_t fnv1a64(const void* data, size_t size);

}  // namespace nvd::net
