#pragma once
// Host side of shaders/unet_maxpool.comp: 2x2x2 max-pool, stride 2, pack4 in and out.
#include <string>

#include "engine/memory.h"
#include "engine/ops/packed_tensor.h"

namespace nvd::gpu {
class Context;
class Pipeline;
class Recorder;
}  // namespace nvd::gpu

namespace nvd::gpu::ops {

class MaxPoolOp {
 public:
  MaxPoolOp(Context& context, const PackedShape& input);
  void record(Recorder& recorder, const BufferRange& input, const BufferRange& output, uint32_t batch,
              const std::string& label) const;
  PackedShape inputShape() const { return input_; }
  PackedShape outputShape() const { return {input_.channels, input_.depth / 2, input_.height / 2, input_.width / 2}; }

 private:
  PackedShape input_;
  uint32_t local_size_ = 64, groups_x_ = 1;
  const Pipeline* pipeline_ = nullptr;
};

}  // namespace nvd::gpu::ops
