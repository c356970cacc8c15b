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
};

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

  // Submits one command buffer and blocks until it has finished.
  void submitAndWait(VkCommandBuffer cmd);

 private:
  Context() = default;
  void initCommon(const ContextOptions& options);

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
  DeviceInfo info_;
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  std::mutex pipelines_mutex_;
  std::map<std::string, std::unique_ptr<Pipeline>> pipelines_;
};

// Every Vulkan device the loader sees, in enumeration order (what `nvd devices` prints).
std::vector<DeviceInfo> listDevices();

// Errors reported by the validation layer through our debug messenger, process-wide.
// Tests assert this stays zero.
uint64_t validationErrorCount();
void resetValidationErrorCount();

}  // namespace nvd::gpu
