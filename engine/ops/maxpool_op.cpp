#include "engine/ops/maxpool_op.h"

#include <algorithm>

#include "core/error.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::gpu::ops {

MaxPoolOp::MaxPoolOp(Context& context, const PackedShape& input) : input_(input) {
  if (input.channels < 1 || input.depth < 2 || input.height < 2 || input.width < 2 || input.depth % 2 ||
      input.height % 2 || input.width % 2)
    throw Error("max-pool 2x: input " + std::to_string(input.depth) + "x" + std::to_string(input.height) + "x" +
                std::to_string(input.width) + " needs even edges and at least one channel");
  const uint32_t lanes = uint32_t(outputShape().voxels()) * uint32_t(input.packs());
  local_size_ = std::min<uint32_t>(64, (lanes + 7) / 8 * 8);
  groups_x_ = (lanes + local_size_ - 1) / local_size_;
  PipelineDesc desc;
  desc.shader = "unet_maxpool";
  desc.spec = {local_size_, uint32_t(input.depth), uint32_t(input.height), uint32_t(input.width),
               uint32_t(input.packs())};
  desc.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  pipeline_ = &context.pipeline(desc);
}

void MaxPoolOp::record(Recorder& recorder, const BufferRange& input, const BufferRange& output, uint32_t batch,
                       const std::string& label) const {
  recorder.dispatch(*pipeline_, {{input, Access::Read}, {output, Access::Write}}, nullptr, 0, groups_x_, 1, batch,
                    label.c_str());
}

}  // namespace nvd::gpu::ops
