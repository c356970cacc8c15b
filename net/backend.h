#pragma once
// How the inference driver runs the network. A backend owns whatever the folded weights
// became on its device and evaluates batches of 32^3 patches. The CPU reference is one;
// the Vulkan engine provides another (constructed from the same FoldedUNet).
#include <memory>
#include <string>

#include "net/folded.h"

namespace nvd::net {

class UNetBackend {
 public:
  virtual ~UNetBackend() = default;

  virtual std::string name() const = 0;    // "cpu-reference", "vulkan", ...
  virtual std::string device() const = 0;  // human-readable device description
  virtual const UNetArchitecture& architecture() const = 0;
  // Largest `count` forward() accepts at once; 0 = no limit. The driver never exceeds it.
  virtual int maxBatch() const { return 0; }

  // patches: count x input_channels x 32 x 32 x 32 floats (NCDHW, D = x, H = y, W = z);
  // logits:  count x output_channels x 32 x 32 x 32 floats, written completely.
  // Must be safe to call repeatedly; it is never called concurrently on one object.
  virtual void forward(const float* patches, int count, float* logits) = 0;
};

// The plain C++ reference (net/cpu_ops.h), one patch after another.
class CpuReferenceBackend : public UNetBackend {
 public:
  explicit CpuReferenceBackend(FoldedUNet net);
  std::string name() const override { return "cpu-reference"; }
  std::string device() const override;
  const UNetArchitecture& architecture() const override { return net_.architecture; }
  void forward(const float* patches, int count, float* logits) override;

 private:
  FoldedUNet net_;
};

}  // namespace nvd::net
