#include "engine/memory.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "engine/context.h"
#include "engine/vk_check.h"

namespace nvd::gpu {
namespace {

constexpr VkBufferUsageFlags kUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
                                      VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT |
                                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

int findMemoryType(const VkPhysicalDeviceMemoryProperties& mem, uint32_t allowed, VkMemoryPropertyFlags want) {
  for (uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((allowed & (1u << i)) && (mem.memoryTypes[i].propertyFlags & want) == want) return int(i);
  return -1;
}

}  // namespace

Arena::Arena(Context& context, MemoryClass memory_class, VkDeviceSize block_size)
    : ctx_(context), class_(memory_class), block_size_(block_size) {
  // The allowed memory types depend only on the usage flags, so one probe buffer tells them.
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = 256;
  bci.usage = kUsage;
  VkBuffer probe;
  NVD_VK(vkCreateBuffer(ctx_.device(), &bci, nullptr, &probe));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx_.device(), probe, &req);
  vkDestroyBuffer(ctx_.device(), probe, nullptr);

  const auto& mem = ctx_.memoryProperties();
  const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  int type = -1;
  if (class_ == MemoryClass::Staging) {
    type = findMemoryType(mem, req.memoryTypeBits, host | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    if (type < 0) type = findMemoryType(mem, req.memoryTypeBits, host);
  } else {
    if (ctx_.info().host_visible_device_local)
      type = findMemoryType(mem, req.memoryTypeBits, host | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type < 0) type = findMemoryType(mem, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type < 0) type = findMemoryType(mem, req.memoryTypeBits, 0);
  }
  if (type < 0) throw Error("Vulkan: no memory type fits nvd's buffers on this device");
  memory_type_ = uint32_t(type);
  heap_index_ = mem.memoryTypes[type].heapIndex;
  const auto flags = mem.memoryTypes[type].propertyFlags;
  host_visible_ = (flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
  host_coherent_ = (flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  // Mapped access without coherence would need flushes everywhere; treat it as unmapped.
  if (host_visible_ && !host_coherent_) host_visible_ = false;
  if (class_ != MemoryClass::Staging && ctx_.forceStaging()) host_visible_ = false;
}

Arena::~Arena() { reset(); }

void Arena::reset() {
  for (auto& b : buffers_) vkDestroyBuffer(ctx_.device(), b->handle, nullptr);
  buffers_.clear();
  for (auto& blk : blocks_) ctx_.keepMemoryBlock({blk.memory, blk.size, memory_type_, heap_index_, blk.mapped});
  blocks_.clear();
}

VkDeviceSize Arena::bytesInUse() const {
  VkDeviceSize total = 0;
  for (auto& b : blocks_) total += b.used;
  return total;
}

Arena::Block& Arena::blockFor(const VkMemoryRequirements& req, const std::string& what) {
  for (auto& blk : blocks_)
    if (alignUp(blk.used, req.alignment) + req.size <= blk.size) return blk;
  Block blk;
  const VkDeviceSize needed = alignUp(req.size, req.alignment);
  // A block of the arena's size, shrunk to what the budget, the heap and the largest
  // allocation still allow, but never below the buffer itself (then reserve says why not).
  VkDeviceSize block = std::min(block_size_, ctx_.deviceMemoryAvailable(heap_index_));
  if (ctx_.info().max_buffer_size) block = std::min(block, ctx_.info().max_buffer_size);
  blk.size = std::max(block, needed);
  Context::MemoryBlock kept;
  if (ctx_.takeMemoryBlock(memory_type_, host_visible_, blk.size, kept)) {
    blk.memory = kept.memory;
    blk.size = kept.size;
    blk.mapped = kept.mapped;
    blocks_.push_back(blk);
    return blocks_.back();
  }
  ctx_.reserveDeviceMemory(blk.size, heap_index_, what);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = blk.size;
  mai.memoryTypeIndex = memory_type_;
  VkResult r = vkAllocateMemory(ctx_.device(), &mai, nullptr, &blk.memory);
  if ((r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) && ctx_.keptMemoryBytes()) {
    ctx_.releaseKeptMemory();  // the driver's own limit: kept blocks give way, then try once more
    r = vkAllocateMemory(ctx_.device(), &mai, nullptr, &blk.memory);
  }
  if (r != VK_SUCCESS) {
    ctx_.releaseDeviceMemory(blk.size, heap_index_);
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
      ctx_.throwDeviceMemoryError(blk.size, what,
                                  std::string("more than ") + ctx_.info().name + " could allocate (" + resultName(r) + ")");
    throwVulkanError("vkAllocateMemory", r);
  }
  if (host_visible_) {
    void* p = nullptr;
    r = vkMapMemory(ctx_.device(), blk.memory, 0, VK_WHOLE_SIZE, 0, &p);
    if (r != VK_SUCCESS) {
      vkFreeMemory(ctx_.device(), blk.memory, nullptr);
      ctx_.releaseDeviceMemory(blk.size, heap_index_);
      if (r == VK_ERROR_OUT_OF_HOST_MEMORY || r == VK_ERROR_MEMORY_MAP_FAILED)
        ctx_.throwDeviceMemoryError(blk.size, what, std::string("more than the host could map (") + resultName(r) + ")");
      throwVulkanError("vkMapMemory", r);
    }
    blk.mapped = static_cast<uint8_t*>(p);
  }
  blocks_.push_back(blk);
  return blocks_.back();
}

const Buffer& Arena::allocate(VkDeviceSize bytes, const std::string& what) {
  if (bytes == 0) bytes = 4;
  if (ctx_.info().max_buffer_size && bytes > ctx_.info().max_buffer_size)
    ctx_.throwDeviceMemoryError(bytes, what,
                                "over the device's largest allocation (maxMemoryAllocationSize, " +
                                    formatBytes(ctx_.info().max_buffer_size) + ")");
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = bytes;
  bci.usage = kUsage;
  auto buf = std::make_unique<Buffer>();
  NVD_VK(vkCreateBuffer(ctx_.device(), &bci, nullptr, &buf->handle));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx_.device(), buf->handle, &req);
  try {
    Block& blk = blockFor(req, what);
    VkDeviceSize offset = alignUp(blk.used, req.alignment);
    NVD_VK(vkBindBufferMemory(ctx_.device(), buf->handle, blk.memory, offset));
    blk.used = offset + req.size;
    buf->size = bytes;
    buf->mapped = blk.mapped ? blk.mapped + offset : nullptr;
  } catch (...) {
    vkDestroyBuffer(ctx_.device(), buf->handle, nullptr);
    throw;
  }
  buffers_.push_back(std::move(buf));
  return *buffers_.back();
}

namespace {

// One-off transfer through a temporary staging buffer, for devices without mapped memory.
void stagedCopy(Context& ctx, const Buffer& device_buffer, void* host, VkDeviceSize bytes, VkDeviceSize offset,
                bool to_device) {
  Arena staging(ctx, MemoryClass::Staging, bytes);
  const Buffer& s = staging.allocate(bytes);
  if (!s.mapped) throw Error("Vulkan: staging memory is not host-visible on this device");
  if (to_device) std::memcpy(s.mapped, host, bytes);

  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx.commandPool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  NVD_VK(vkAllocateCommandBuffers(ctx.device(), &ai, &cmd));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(cmd, &bi);
  VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  before.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  before.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &before, 0,
                       nullptr, 0, nullptr);
  VkBufferCopy region{};
  region.size = bytes;
  if (to_device) {
    region.dstOffset = offset;
    vkCmdCopyBuffer(cmd, s.handle, device_buffer.handle, 1, &region);
  } else {
    region.srcOffset = offset;
    vkCmdCopyBuffer(cmd, device_buffer.handle, s.handle, 1, &region);
  }
  VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  after.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  after.dstAccessMask = VK_ACCESS_HOST_READ_BIT | VK_ACCESS_MEMORY_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                       0, 1, &after, 0, nullptr, 0, nullptr);
  vkEndCommandBuffer(cmd);
  try {
    ctx.submitAndWait(cmd);
  } catch (...) {
    vkFreeCommandBuffers(ctx.device(), ctx.commandPool(), 1, &cmd);
    throw;
  }
  vkFreeCommandBuffers(ctx.device(), ctx.commandPool(), 1, &cmd);
  if (!to_device) std::memcpy(host, s.mapped, bytes);
}

void checkRange(const Buffer& b, VkDeviceSize bytes, VkDeviceSize offset, const char* what) {
  if (offset + bytes > b.size)
    throw Error(std::string("GPU ") + what + " of " + std::to_string(bytes) + " bytes at offset " +
                std::to_string(offset) + " overruns a buffer of " + std::to_string(b.size) + " bytes");
}

}  // namespace

void upload(Context& ctx, const Buffer& dst, const void* src, VkDeviceSize bytes, VkDeviceSize dst_offset) {
  checkRange(dst, bytes, dst_offset, "upload");
  if (bytes == 0) return;
  if (dst.mapped) {
    std::memcpy(dst.mapped + dst_offset, src, bytes);
    return;
  }
  stagedCopy(ctx, dst, const_cast<void*>(src), bytes, dst_offset, true);
}

void download(Context& ctx, const Buffer& src, void* dst, VkDeviceSize bytes, VkDeviceSize src_offset) {
  checkRange(src, bytes, src_offset, "download");
  if (bytes == 0) return;
  if (src.mapped) {
    std::memcpy(dst, src.mapped + src_offset, bytes);
    return;
  }
  stagedCopy(ctx, src, dst, bytes, src_offset, false);
}

}  // namespace nvd::gpu
