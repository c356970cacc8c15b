#pragma once
// The Vulkan context: either owns its instance/device/queue, or borrows an application's
// (Kompute's habit) and then never destroys what it borrowed. Everything the engine creates
// on top (command pool, pipelines, memory) is always ours and always destroyed by us.
#include <vulkan/vulkan.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace nvd::gpu {

struct DeviceInfo {
  int index = -1;
  std::string name;
  std::string type;          // "discrete", "integrated", "virtual", "cpu", "other"
  std::string driver;        // driver name and info, e.g. "llvmpipe: Mesa 22.3.6 (LLVM 15.0.6)"
  uint32_t api_version = 0;
  uint32_t subgroup_size = 0;
  VkDeviceSize max_storage_buffer_range = 0;
  VkDeviceSize min_storage_buffer_offset_alignment = 0;
  VkDeviceSize max_uniform_buffer_range = 0;
  VkDeviceSize min_uniform_buffer_offset_alignment = 0;
  VkDeviceSize min_texel_buffer_offset_alignment = 0;
  uint32_t max_texel_buffer_elements = 0;
  VkDeviceSize non_coherent_atom_size = 0;
  VkDeviceSize max_buffer_size = 0;
  uint32_t max_workgroup_count[3] = {0, 0, 0};
  uint32_t max_workgroup_invocations = 0;
  uint32_t max_push_constants = 0;
  float timestamp_period_ns = 0.0f;
  bool has_timestamps = false;
  bool host_visible_device_local = false;  // the fast path: map device memory directly
  // shaderInt64 enabled on the device: shaders may store a vec4 as two 64-bit words, half
  // the per-lane scalar stores on llvmpipe. Borrowed devices: as BorrowedDevice says.
  bool shader_int64 = false;
};

struct ContextOptions {
  int device_index = -1;     // -1: NVD_DEVICE env var, else discrete > integrated > CPU
  bool validation = false;   // also enabled by NVD_VALIDATION=1 in the environment
  bool profiling = false;    // timestamp queries per recorded op
  // Use staging copies even where device memory is host-visible (also NVD_FORCE_STAGING=1):
  // the discrete-GPU transfer path, testable on lavapipe.
  bool force_staging = false;
  // Cap on the device memory the engine allocates, in bytes; 0: the NVD_DEVICE_MEMORY_BUDGET
  // environment variable (bytes with an optional K/M/G/T suffix, binary units), else no cap
  // beyond the device's heaps. See Context::reserveDeviceMemory.
  VkDeviceSize memory_budget = 0;
};

// "268435456", "256M", "256MiB", "2G", "1.5G" -> bytes (binary units). Throws nvd::Error
// naming `what` for anything else, or for 0.
VkDeviceSize parseMemorySize(const std::string& text, const std::string& what);
// 2147483648 -> "2.0 GiB", 67108864 -> "64 MiB".
std::string formatBytes(VkDeviceSize bytes);

// Host memory nvd may still use: MemAvailable of /proc/meminfo, capped by the
// NVD_HOST_MEMORY_LIMIT environment variable (same syntax as NVD_DEVICE_MEMORY_BUDGET);
// 0 when neither is known. Stages check their big host grids against it before allocating,
// so an over-large grid is one error line rather than an out-of-memory kill.
uint64_t hostMemoryAvailable();
// The name of that limit for messages: "NVD_HOST_MEMORY_LIMIT" or "MemAvailable".
std::string hostMemoryLimitName();

// Handles an application hands over. The engine uses them and never destroys them. The
// application must not use `queue` from another thread while the engine submits to it.
struct BorrowedDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  bool shader_int64_enabled = false;  // the application enabled VkPhysicalDeviceFeatures::shaderInt64
};

class Pipeline;
struct PipelineDesc;

class Context {
 public:
  static std::unique_ptr<Context> create(const ContextOptions& options = {});
  static std::unique_ptr<Context> borrow(const BorrowedDevice& handles, const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queue_family_; }
  VkCommandPool commandPool() const { return command_pool_; }
  const DeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_properties_; }
  bool profiling() const { return profiling_ && info_.has_timestamps; }
  bool ownsDevice() const { return owns_device_; }
  bool forceStaging() const { return force_staging_; }

  // Pipelines are cached by (shader, specialization constants, bindings).
  const Pipeline& pipeline(const PipelineDesc& desc);
  size_t pipelineCount() const;

  // Submits one command buffer and blocks until it has finished.
  void submitAndWait(VkCommandBuffer cmd);

  // Device memory accounting over every VkDeviceMemory the engine allocates (arenas do this).
  // reserveDeviceMemory throws one nvd::Error line when `bytes` more on `heap_index` would
  // exceed the budget or the heap's size, e.g. "device memory: the 512^3 UDF needs 2.0 GiB
  // (64 MiB already allocated), over the 256 MiB budget (NVD_DEVICE_MEMORY_BUDGET); use a lower
  // --resolution". `what` names the allocation ("a GPU buffer" when empty). On a CPU device
  // (lavapipe) device memory is host memory and the heap size it reports is nominal, so
  // there the heap check is against hostMemoryAvailable() instead.
  void reserveDeviceMemory(VkDeviceSize bytes, uint32_t heap_index, const std::string& what);
  void releaseDeviceMemory(VkDeviceSize bytes, uint32_t heap_index);
  VkDeviceSize memoryBudget() const { return memory_budget_; }  // 0: none
  void setMemoryBudget(VkDeviceSize bytes) { memory_budget_ = bytes; }
  VkDeviceSize deviceMemoryInUse() const;  // held by arenas (not the kept blocks below)
  // The most device memory allocated at once (kept blocks included) since the context was
  // made or resetDeviceMemoryPeak() was called: what a GPU must hold for the work in between.
  VkDeviceSize deviceMemoryPeak() const;
  void resetDeviceMemoryPeak();
  // Bytes the budget and the heap still allow (the smaller of the two).
  VkDeviceSize deviceMemoryAvailable(uint32_t heap_index) const;
  // The one-line error for an allocation that failed or would exceed `limit`.
  [[noreturn]] void throwDeviceMemoryError(VkDeviceSize bytes, const std::string& what, const std::string& limit) const;

  // Memory blocks that arenas gave back, kept for the next arena instead of freed. On a CPU
  // device (lavapipe) a fresh block's pages are first touched inside the dispatch that writes
  // them, which on the CI-class VM costs about 2 ms per MB (a 256^3 label grid: 150 ms, more
  // than the pass itself); a kept block's pages are already there. A kept block stays counted
  // against the budget and the heap (not in deviceMemoryInUse); reserveDeviceMemory frees the kept
  // blocks before it would refuse an allocation, and releaseKeptMemory frees them when a caller
  // is done with the GPU for now.
  // Contents are whatever the last arena left (Vulkan promises nothing for new memory either).
  struct MemoryBlock {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    uint32_t memory_type = 0;
    uint32_t heap_index = 0;
    uint8_t* mapped = nullptr;  // mapped for the whole block, or null
  };
  void keepMemoryBlock(const MemoryBlock& block);
  // The smallest kept block of `memory_type`, mapped or not as asked, of at least `min_size`.
  bool takeMemoryBlock(uint32_t memory_type, bool mapped, VkDeviceSize min_size, MemoryBlock& block);
  void releaseKeptMemory();
  VkDeviceSize keptMemoryBytes() const;

 private:
  Context() = default;
  void initCommon(const ContextOptions& options);
  // Why `bytes` more on `heap_index` cannot be had (the limit, for throwDeviceMemoryError), or
  // empty; memory_mutex_ held.
  std::string refusalLocked(VkDeviceSize bytes, uint32_t heap_index) const;
  static constexpr uint32_t kAllHeaps = ~0u;
  VkDeviceSize keptBytesLocked(uint32_t heap_index) const;  // kept blocks on heap_index (or all)

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkPipelineCache pipeline_cache_ = VK_NULL_HANDLE;
  bool owns_device_ = false;
  bool profiling_ = false;
  bool force_staging_ = false;
  VkDeviceSize memory_budget_ = 0;
  mutable std::mutex memory_mutex_;
  VkDeviceSize memory_in_use_ = 0;
  VkDeviceSize memory_peak_ = 0;
  VkDeviceSize heap_in_use_[VK_MAX_MEMORY_HEAPS] = {};
  std::vector<MemoryBlock> kept_blocks_;  // guarded by memory_mutex_
  DeviceInfo info_;
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  mutable std::mutex pipelines_mutex_;
  std::map<std::string, std::unique_ptr<Pipeline>> pipelines_;
};

// Every Vulkan device the loader sees, in enumeration order (what `nvd devices` prints).
std::vector<DeviceInfo> listDevices();

// Errors reported by the validation layer through our debug messenger, process-wide.
// Tests assert this stays zero.
uint64_t validationErrorCount();
void resetValidationErrorCount();

}  // namespace nvd::gpu
