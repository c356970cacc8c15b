#include "engine/recorder.h"

#include "core/error.h"
#include "engine/context.h"
#include "engine/pipeline.h"
#include "engine/vk_check.h"

namespace nvd::gpu {
namespace {
constexpr uint32_t kSetsPerPool = 256;
constexpr uint32_t kMaxQueries = 4096;
}  // namespace

Recorder::Recorder(Context& context) : ctx_(context) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx_.commandPool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  NVD_VK(vkAllocateCommandBuffers(ctx_.device(), &ai, &cmd_));
  if (ctx_.profiling()) {
    VkQueryPoolCreateInfo qci{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qci.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qci.queryCount = kMaxQueries;
    NVD_VK(vkCreateQueryPool(ctx_.device(), &qci, nullptr, &queries_));
  }
}

Recorder::~Recorder() {
  VkDevice dev = ctx_.device();
  if (recording_) vkEndCommandBuffer(cmd_);
  for (auto p : pools_) vkDestroyDescriptorPool(dev, p, nullptr);
  for (auto v : views_) vkDestroyBufferView(dev, v, nullptr);
  if (queries_) vkDestroyQueryPool(dev, queries_, nullptr);
  vkFreeCommandBuffers(dev, ctx_.commandPool(), 1, &cmd_);
}

void Recorder::begin() {
  if (recording_) return;
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  NVD_VK(vkBeginCommandBuffer(cmd_, &bi));
  recording_ = true;
  touched_.clear();
  query_count_ = 0;
  query_labels_.clear();
  if (queries_) {
    vkCmdResetQueryPool(cmd_, queries_, 0, kMaxQueries);
    timestamp("");
  }
}

void Recorder::timestamp(const char* label) {
  if (!queries_ || query_count_ >= kMaxQueries) return;
  vkCmdWriteTimestamp(cmd_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries_, query_count_++);
  query_labels_.push_back(label ? label : "");
}

bool Recorder::conflicts(const Touched& access) const {
  for (const auto& t : touched_)
    if (t.buffer == access.buffer && access.begin < t.end && t.begin < access.end && (access.write || t.write))
      return true;
  return false;
}

// All accesses of one command are checked before any is recorded, so a barrier emitted for
// one binding never forgets the other bindings of the same command.
void Recorder::track(const std::vector<Touched>& accesses) {
  bool hazard = false;
  for (const auto& a : accesses) hazard = hazard || conflicts(a);
  if (hazard) {
    VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_UNIFORM_READ_BIT |
                       VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    const VkPipelineStageFlags stages = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    vkCmdPipelineBarrier(cmd_, stages, stages, 0, 1, &mb, 0, nullptr, 0, nullptr);
    touched_.clear();
    ++barriers_;
  }
  touched_.insert(touched_.end(), accesses.begin(), accesses.end());
}

VkDescriptorSet Recorder::allocateSet(VkDescriptorSetLayout layout) {
  while (true) {
    if (pool_cursor_ == pools_.size()) {
      VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSetsPerPool * 16},
                                      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSetsPerPool * 4},
                                      {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kSetsPerPool * 8},
                                      {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, kSetsPerPool * 4}};
      VkDescriptorPoolCreateInfo pci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
      pci.maxSets = kSetsPerPool;
      pci.poolSizeCount = 4;
      pci.pPoolSizes = sizes;
      VkDescriptorPool pool;
      NVD_VK(vkCreateDescriptorPool(ctx_.device(), &pci, nullptr, &pool));
      pools_.push_back(pool);
    }
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pools_[pool_cursor_];
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &layout;
    VkDescriptorSet set;
    VkResult r = vkAllocateDescriptorSets(ctx_.device(), &ai, &set);
    if (r == VK_SUCCESS) return set;
    if (r != VK_ERROR_OUT_OF_POOL_MEMORY && r != VK_ERROR_FRAGMENTED_POOL)
      throwVulkanError("vkAllocateDescriptorSets", r);
    ++pool_cursor_;
  }
}

void Recorder::dispatch(const Pipeline& pipeline, const std::vector<Binding>& bindings, const void* push,
                        uint32_t push_bytes, uint32_t gx, uint32_t gy, uint32_t gz, const char* label) {
  const auto& desc = pipeline.desc();
  const auto& info = ctx_.info();
  if (bindings.size() != desc.bindings.size())
    throw Error("engine: shader '" + desc.shader + "' expects " + std::to_string(desc.bindings.size()) +
                " bindings, got " + std::to_string(bindings.size()));
  if (push_bytes != desc.push_constant_bytes)
    throw Error("engine: shader '" + desc.shader + "' push constant size mismatch");
  if (gx == 0 || gy == 0 || gz == 0) return;
  if (gx > info.max_workgroup_count[0] || gy > info.max_workgroup_count[1] || gz > info.max_workgroup_count[2])
    throw Error("engine: dispatch of '" + desc.shader + "' exceeds the device's workgroup count limit");
  begin();

  std::vector<VkDescriptorBufferInfo> infos(bindings.size());
  std::vector<VkBufferView> views(bindings.size(), VK_NULL_HANDLE);
  std::vector<VkWriteDescriptorSet> writes(bindings.size());
  VkDescriptorSet set = allocateSet(pipeline.setLayout());
  std::vector<Touched> accesses;
  for (size_t i = 0; i < bindings.size(); ++i) {
    const auto& r = bindings[i].range;
    if (!r.buffer || !r.buffer->handle) throw Error("engine: binding " + std::to_string(i) + " of '" + desc.shader + "' is empty");
    VkDeviceSize range = r.range == VK_WHOLE_SIZE ? r.buffer->size - r.offset : r.range;
    const VkDescriptorType type = desc.bindings[i];
    const bool uniform = type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    const bool texel = type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER || type == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
    const VkFormat format = texel ? desc.texelFormat(i) : VK_FORMAT_UNDEFINED;
    const VkDeviceSize texel_bytes = texel ? texelBytes(format) : 1;
    if (texel) range -= range % texel_bytes;  // whole texels
    const VkDeviceSize limit = texel     ? VkDeviceSize(info.max_texel_buffer_elements) * texel_bytes
                               : uniform ? info.max_uniform_buffer_range
                                         : info.max_storage_buffer_range;
    const VkDeviceSize align = texel     ? info.min_texel_buffer_offset_alignment
                               : uniform ? info.min_uniform_buffer_offset_alignment
                                         : info.min_storage_buffer_offset_alignment;
    if (range > limit)
      throw Error("engine: binding " + std::to_string(i) + " of '" + desc.shader + "' spans " +
                  std::to_string(range) + " bytes, over the device limit of " + std::to_string(limit));
    if (align && r.offset % align)
      throw Error("engine: binding " + std::to_string(i) + " of '" + desc.shader + "' offset is misaligned");
    if (r.offset + range > r.buffer->size) throw Error("engine: binding range overruns its buffer");
    infos[i] = {r.buffer->handle, r.offset, range};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = uint32_t(i);
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = desc.bindings[i];
    if (texel) {
      if (range == 0) throw Error("engine: texel binding " + std::to_string(i) + " of '" + desc.shader + "' is empty");
      VkBufferViewCreateInfo vci{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
      vci.buffer = r.buffer->handle;
      vci.format = format;
      vci.offset = r.offset;
      vci.range = range;
      NVD_VK(vkCreateBufferView(ctx_.device(), &vci, nullptr, &views[i]));
      views_.push_back(views[i]);
      writes[i].pTexelBufferView = &views[i];
    } else {
      writes[i].pBufferInfo = &infos[i];
    }
    accesses.push_back({r.buffer->handle, r.offset, r.offset + range, bindings[i].access != Access::Read});
  }
  track(accesses);
  vkUpdateDescriptorSets(ctx_.device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
  vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
  vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
  if (push_bytes) vkCmdPushConstants(cmd_, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes, push);
  vkCmdDispatch(cmd_, gx, gy, gz);
  ++dispatches_;
  timestamp(label ? label : desc.shader.c_str());
}

void Recorder::fill(const Buffer& buffer, uint32_t value, VkDeviceSize offset, VkDeviceSize bytes) {
  begin();
  VkDeviceSize size = bytes == VK_WHOLE_SIZE ? buffer.size - offset : bytes;
  track({{buffer.handle, offset, offset + size, true}});
  vkCmdFillBuffer(cmd_, buffer.handle, offset, size & ~VkDeviceSize(3), value);
  timestamp("fill");
}

void Recorder::copy(const Buffer& src, const Buffer& dst, VkDeviceSize bytes, VkDeviceSize src_offset,
                    VkDeviceSize dst_offset) {
  begin();
  track({{src.handle, src_offset, src_offset + bytes, false}, {dst.handle, dst_offset, dst_offset + bytes, true}});
  VkBufferCopy region{src_offset, dst_offset, bytes};
  vkCmdCopyBuffer(cmd_, src.handle, dst.handle, 1, &region);
  timestamp("copy");
}

void Recorder::submitAndWait() {
  if (!recording_) return;
  VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  mb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &mb, 0, nullptr, 0, nullptr);
  NVD_VK(vkEndCommandBuffer(cmd_));
  recording_ = false;
  ctx_.submitAndWait(cmd_);
  NVD_VK(vkResetCommandBuffer(cmd_, 0));
  for (auto p : pools_) vkResetDescriptorPool(ctx_.device(), p, 0);
  for (auto v : views_) vkDestroyBufferView(ctx_.device(), v, nullptr);
  views_.clear();
  pool_cursor_ = 0;
  touched_.clear();

  timings_.clear();
  if (queries_ && query_count_ > 1) {
    std::vector<uint64_t> ticks(query_count_);
    NVD_VK(vkGetQueryPoolResults(ctx_.device(), queries_, 0, query_count_, ticks.size() * 8, ticks.data(), 8,
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double ns = ctx_.info().timestamp_period_ns;
    for (uint32_t i = 1; i < query_count_; ++i)
      timings_.push_back({query_labels_[i], double(ticks[i] - ticks[i - 1]) * ns * 1e-6});
  }
}

}  // namespace nvd::gpu
