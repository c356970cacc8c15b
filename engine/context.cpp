#include "engine/context.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "engine/pipeline.h"
#include "engine/vk_check.h"

namespace nvd::gpu {
namespace {

std::atomic<uint64_t> g_validation_errors{0};

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++g_validation_errors;
    std::fprintf(stderr, "vulkan validation error: %s\n", data->pMessage);
  } else if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    std::fprintf(stderr, "vulkan validation warning: %s\n", data->pMessage);
  }
  return VK_FALSE;
}

bool envFlag(const char* name) {
  const char* v = std::getenv(name);
  return v && *v && std::strcmp(v, "0") != 0;
}

bool layerAvailable(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

const char* typeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

int typePreference(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

int computeQueueFamily(VkPhysicalDevice pd) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  for (uint32_t i = 0; i < n; ++i)
    if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return int(i);
  return -1;
}

DeviceInfo describe(VkPhysicalDevice pd, int index, uint32_t queue_family) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  driver.pNext = &subgroup;
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &driver;
  vkGetPhysicalDeviceProperties2(pd, &props);
  const auto& p = props.properties;
  const auto& lim = p.limits;

  DeviceInfo info;
  info.index = index;
  info.name = p.deviceName;
  info.type = typeName(p.deviceType);
  info.driver = std::string(driver.driverName) + ": " + driver.driverInfo;
  info.api_version = p.apiVersion;
  info.subgroup_size = subgroup.subgroupSize;
  info.max_storage_buffer_range = lim.maxStorageBufferRange;
  info.min_storage_buffer_offset_alignment = lim.minStorageBufferOffsetAlignment;
  info.max_uniform_buffer_range = lim.maxUniformBufferRange;
  info.min_uniform_buffer_offset_alignment = lim.minUniformBufferOffsetAlignment;
  info.min_texel_buffer_offset_alignment = lim.minTexelBufferOffsetAlignment;
  info.max_texel_buffer_elements = lim.maxTexelBufferElements;
  info.non_coherent_atom_size = lim.nonCoherentAtomSize;
  {
    VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    p2.pNext = &m3;
    vkGetPhysicalDeviceProperties2(pd, &p2);
    info.max_buffer_size = m3.maxMemoryAllocationSize;
  }
  for (int i = 0; i < 3; ++i) info.max_workgroup_count[i] = lim.maxComputeWorkGroupCount[i];
  info.max_workgroup_invocations = lim.maxComputeWorkGroupInvocations;
  info.max_push_constants = lim.maxPushConstantsSize;
  info.timestamp_period_ns = lim.timestampPeriod;

  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  info.has_timestamps = queue_family < n && families[queue_family].timestampValidBits > 0 &&
                        lim.timestampComputeAndGraphics;

  // Mapped device memory is the fast path only where it is the device's own memory:
  // CPU drivers and integrated GPUs. Discrete GPUs go through staging copies.
  VkPhysicalDeviceMemoryProperties mem;
  vkGetPhysicalDeviceMemoryProperties(pd, &mem);
  const VkMemoryPropertyFlags both = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
  bool mapped_device_local = false;
  for (uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((mem.memoryTypes[i].propertyFlags & both) == both) mapped_device_local = true;
  info.host_visible_device_local =
      mapped_device_local && p.deviceType != VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
  return info;
}

VkInstance createInstance(bool validation, VkDebugUtilsMessengerEXT* messenger) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "nvd";
  app.pEngineName = "nvd";
  app.apiVersion = VK_API_VERSION_1_2;

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  const char* kValidation = "VK_LAYER_KHRONOS_validation";
  if (validation) {
    if (!layerAvailable(kValidation))
      throw Error("Vulkan validation was requested but VK_LAYER_KHRONOS_validation is not installed "
                  "(apt-get install vulkan-validationlayers)");
    layers.push_back(kValidation);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = onValidationMessage;

  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messenger_info;

  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = uint32_t(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  ci.enabledExtensionCount = uint32_t(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  if (validation) ci.pNext = &features;

  VkInstance instance = VK_NULL_HANDLE;
  VkResult r = vkCreateInstance(&ci, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
    throw Error("no Vulkan device: the Vulkan loader found no driver (for the CPU driver: apt-get install "
                "mesa-vulkan-drivers)");
  if (r != VK_SUCCESS) throwVulkanError("vkCreateInstance", r);

  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) {
      vkDestroyInstance(instance, nullptr);
      throw Error("Vulkan validation: vkCreateDebugUtilsMessengerEXT is unavailable");
    }
    NVD_VK(create(instance, &messenger_info, nullptr, messenger));
  }
  return instance;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t n = 0;
  NVD_VK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
  std::vector<VkPhysicalDevice> devices(n);
  NVD_VK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
  return devices;
}

int chooseDevice(const std::vector<VkPhysicalDevice>& devices, int requested) {
  if (devices.empty()) throw Error("no Vulkan device: the driver reports no physical devices");
  if (requested < 0) {
    if (const char* env = std::getenv("NVD_DEVICE"); env && *env) {
      char* end = nullptr;
      long v = std::strtol(env, &end, 10);
      if (*end != '\0' || v < 0) throw Error(std::string("NVD_DEVICE='") + env + "' is not a device index");
      requested = int(v);
    }
  }
  if (requested >= 0) {
    if (requested >= int(devices.size()))
      throw Error("Vulkan device " + std::to_string(requested) + " does not exist (" +
                  std::to_string(devices.size()) + " found; see `nvd devices`)");
    if (computeQueueFamily(devices[requested]) < 0)
      throw Error("Vulkan device " + std::to_string(requested) + " has no compute queue");
    return requested;
  }
  int best = -1, best_score = -1;
  for (size_t i = 0; i < devices.size(); ++i) {
    if (computeQueueFamily(devices[i]) < 0) continue;
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(devices[i], &p);
    int score = typePreference(p.deviceType);
    if (score > best_score) best = int(i), best_score = score;
  }
  if (best < 0) throw Error("no Vulkan device with a compute queue");
  return best;
}

}  // namespace

VkDeviceSize parseMemorySize(const std::string& text, const std::string& what) {
  auto bad = [&]() -> Error {
    return Error(what + "='" + text + "' is not a memory size (bytes, or a number with K, M, G or T: 256M, 2G)");
  };
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || errno != 0 || !std::isfinite(v) || v <= 0) throw bad();
  std::string unit(end);
  for (auto& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() >= 2 && unit.compare(unit.size() - 2, 2, "IB") == 0) unit.resize(unit.size() - 2);
  else if (unit.size() >= 2 && unit.back() == 'B') unit.pop_back();
  double scale = 1;
  if (unit == "" || unit == "B") scale = 1;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024;
  else if (unit == "G") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T") scale = 1024.0 * 1024 * 1024 * 1024;
  else throw bad();
  const double bytes = std::floor(v * scale);
  if (bytes < 1 || bytes > 9.0e18) throw bad();
  return VkDeviceSize(bytes);
}

std::string formatBytes(VkDeviceSize bytes) {
  char buf[64];
  const double b = double(bytes);
  if (bytes < 1024) std::snprintf(buf, sizeof buf, "%llu bytes", static_cast<unsigned long long>(bytes));
  else if (bytes < (1ull << 20)) std::snprintf(buf, sizeof buf, "%.0f KiB", b / 1024);
  else if (bytes < (1ull << 30)) std::snprintf(buf, sizeof buf, b < 10.0 * (1 << 20) ? "%.1f MiB" : "%.0f MiB", b / (1 << 20));
  else std::snprintf(buf, sizeof buf, "%.1f GiB", b / double(1ull << 30));
  return buf;
}

uint64_t hostMemoryAvailable() {
  uint64_t avail = 0;
  if (std::FILE* f = std::fopen("/proc/meminfo", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      unsigned long long kb = 0;
      if (std::sscanf(line, "MemAvailable: %llu kB", &kb) == 1) {
        avail = uint64_t(kb) * 1024;
        break;
      }
    }
    std::fclose(f);
  }
  if (const char* env = std::getenv("NVD_HOST_MEMORY_LIMIT"); env && *env) {
    const uint64_t cap = parseMemorySize(env, "NVD_HOST_MEMORY_LIMIT");
    avail = avail ? std::min(avail, cap) : cap;
  }
  return avail;
}

std::string hostMemoryLimitName() {
  const char* env = std::getenv("NVD_HOST_MEMORY_LIMIT");
  return env && *env ? "NVD_HOST_MEMORY_LIMIT" : "MemAvailable";
}

void Context::throwDeviceMemoryError(VkDeviceSize bytes, const std::string& what, const std::string& limit) const {
  const VkDeviceSize in_use = deviceMemoryInUse();
  std::string msg = "device memory: " + (what.empty() ? "a GPU buffer" : what) + " needs " + formatBytes(bytes);
  if (in_use) msg += " (" + formatBytes(in_use) + " already allocated)";
  throw Error(msg + ", " + limit + "; use a lower --resolution");
}

void Context::keepMemoryBlock(const MemoryBlock& block) {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  kept_blocks_.push_back(block);
}

VkDeviceSize Context::keptBytesLocked(uint32_t heap_index) const {
  VkDeviceSize total = 0;
  for (const MemoryBlock& b : kept_blocks_)
    if (heap_index == kAllHeaps || b.heap_index == heap_index) total += b.size;
  return total;
}

bool Context::takeMemoryBlock(uint32_t memory_type, bool mapped, VkDeviceSize min_size, MemoryBlock& block) {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  // Taking a block makes it live again, so it must fit the budget as a new one would.
  const VkDeviceSize live = memory_in_use_ - keptBytesLocked(kAllHeaps);
  int best = -1;
  for (size_t i = 0; i < kept_blocks_.size(); ++i) {
    const MemoryBlock& b = kept_blocks_[i];
    if (b.memory_type != memory_type || (b.mapped != nullptr) != mapped || b.size < min_size) continue;
    if (memory_budget_ && (b.size > memory_budget_ || live > memory_budget_ - b.size)) continue;
    if (best < 0 || b.size < kept_blocks_[size_t(best)].size) best = int(i);
  }
  if (best < 0) return false;
  block = kept_blocks_[size_t(best)];
  kept_blocks_.erase(kept_blocks_.begin() + best);
  return true;
}

void Context::releaseKeptMemory() {
  std::vector<MemoryBlock> blocks;
  {
    std::lock_guard<std::mutex> lock(memory_mutex_);
    blocks.swap(kept_blocks_);
  }
  for (const MemoryBlock& b : blocks) {
    if (b.mapped) vkUnmapMemory(device_, b.memory);
    vkFreeMemory(device_, b.memory, nullptr);
    releaseDeviceMemory(b.size, b.heap_index);
  }
}

VkDeviceSize Context::keptMemoryBytes() const {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  return keptBytesLocked(kAllHeaps);
}

std::string Context::refusalLocked(VkDeviceSize bytes, uint32_t heap_index) const {
  if (memory_budget_ && (bytes > memory_budget_ || memory_in_use_ > memory_budget_ - bytes))
    return "over the " + formatBytes(memory_budget_) + " budget (NVD_DEVICE_MEMORY_BUDGET)";
  if (info_.type == "cpu") {
    // Device memory is host memory here: what the host still has is the real limit.
    const uint64_t host = hostMemoryAvailable();
    if (host && bytes > host)
      return "over the " + formatBytes(host) + " of host memory available (" + hostMemoryLimitName() + ") to " +
             info_.name + ", a CPU device";
  } else if (heap_index < memory_properties_.memoryHeapCount) {
    const VkDeviceSize heap = memory_properties_.memoryHeaps[heap_index].size;
    if (heap && (bytes > heap || heap_in_use_[heap_index] > heap - bytes))
      return "over the " + formatBytes(heap) + " memory heap of " + info_.name;
  }
  return {};
}

void Context::reserveDeviceMemory(VkDeviceSize bytes, uint32_t heap_index, const std::string& what) {
  std::unique_lock<std::mutex> lock(memory_mutex_);
  std::string refusal = refusalLocked(bytes, heap_index);
  if (!refusal.empty() && !kept_blocks_.empty()) {  // kept blocks give way first
    lock.unlock();
    releaseKeptMemory();
    lock.lock();
    refusal = refusalLocked(bytes, heap_index);
  }
  if (!refusal.empty()) {
    lock.unlock();
    throwDeviceMemoryError(bytes, what, refusal);
  }
  if (heap_index < memory_properties_.memoryHeapCount) heap_in_use_[heap_index] += bytes;
  memory_in_use_ += bytes;
  memory_peak_ = std::max(memory_peak_, memory_in_use_);
}

void Context::releaseDeviceMemory(VkDeviceSize bytes, uint32_t heap_index) {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  memory_in_use_ -= std::min(bytes, memory_in_use_);
  if (heap_index < memory_properties_.memoryHeapCount)
    heap_in_use_[heap_index] -= std::min(bytes, heap_in_use_[heap_index]);
}

VkDeviceSize Context::deviceMemoryInUse() const {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  return memory_in_use_ - keptBytesLocked(kAllHeaps);
}

VkDeviceSize Context::deviceMemoryPeak() const {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  return memory_peak_;
}

void Context::resetDeviceMemoryPeak() {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  memory_peak_ = memory_in_use_;
}

VkDeviceSize Context::deviceMemoryAvailable(uint32_t heap_index) const {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  // Kept blocks count as available: reserveDeviceMemory frees them when it needs the room.
  const VkDeviceSize kept_on_heap = keptBytesLocked(heap_index);
  const VkDeviceSize in_use = memory_in_use_ - keptBytesLocked(kAllHeaps);
  VkDeviceSize left = ~VkDeviceSize(0);
  if (memory_budget_) left = memory_budget_ > in_use ? memory_budget_ - in_use : 0;
  if (info_.type == "cpu") {
    if (const uint64_t host = hostMemoryAvailable()) left = std::min<VkDeviceSize>(left, host + kept_on_heap);
  } else if (heap_index < memory_properties_.memoryHeapCount && memory_properties_.memoryHeaps[heap_index].size) {
    const VkDeviceSize heap = memory_properties_.memoryHeaps[heap_index].size;
    const VkDeviceSize heap_used = heap_in_use_[heap_index] - std::min(kept_on_heap, heap_in_use_[heap_index]);
    left = std::min(left, heap > heap_used ? heap - heap_used : VkDeviceSize(0));
  }
  return left;
}

uint64_t validationErrorCount() { return g_validation_errors.load(); }
void resetValidationErrorCount() { g_validation_errors = 0; }

std::vector<DeviceInfo> listDevices() {
  VkDebugUtilsMessengerEXT unused = VK_NULL_HANDLE;
  VkInstance instance = createInstance(false, &unused);
  std::vector<DeviceInfo> out;
  try {
    auto devices = physicalDevices(instance);
    for (size_t i = 0; i < devices.size(); ++i) {
      int qf = computeQueueFamily(devices[i]);
      out.push_back(describe(devices[i], int(i), qf < 0 ? 0 : uint32_t(qf)));
    }
  } catch (...) {
    vkDestroyInstance(instance, nullptr);
    throw;
  }
  vkDestroyInstance(instance, nullptr);
  return out;
}

std::unique_ptr<Context> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> ctx(new Context());
  ctx->owns_device_ = true;
  const bool validation = options.validation || envFlag("NVD_VALIDATION");
  ctx->instance_ = createInstance(validation, &ctx->messenger_);
  auto devices = physicalDevices(ctx->instance_);
  int index = chooseDevice(devices, options.device_index);
  ctx->physical_ = devices[index];
  ctx->queue_family_ = uint32_t(computeQueueFamily(ctx->physical_));

  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = ctx->queue_family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  VkPhysicalDeviceFeatures supported{}, enabled{};
  vkGetPhysicalDeviceFeatures(ctx->physical_, &supported);
  enabled.shaderInt64 = supported.shaderInt64;
  dci.pEnabledFeatures = &enabled;
  NVD_VK(vkCreateDevice(ctx->physical_, &dci, nullptr, &ctx->device_));
  vkGetDeviceQueue(ctx->device_, ctx->queue_family_, 0, &ctx->queue_);
  ctx->info_ = describe(ctx->physical_, index, ctx->queue_family_);
  ctx->info_.shader_int64 = enabled.shaderInt64 == VK_TRUE;
  ctx->initCommon(options);
  return ctx;
}

std::unique_ptr<Context> Context::borrow(const BorrowedDevice& h, const ContextOptions& options) {
  if (!h.instance || !h.physical_device || !h.device || !h.queue)
    throw Error("borrowed Vulkan device: instance, physical device, device and queue must all be set");
  std::unique_ptr<Context> ctx(new Context());
  ctx->owns_device_ = false;
  ctx->instance_ = h.instance;
  ctx->physical_ = h.physical_device;
  ctx->device_ = h.device;
  ctx->queue_ = h.queue;
  ctx->queue_family_ = h.queue_family;
  int index = -1;
  auto devices = physicalDevices(h.instance);
  for (size_t i = 0; i < devices.size(); ++i)
    if (devices[i] == h.physical_device) index = int(i);
  ctx->info_ = describe(ctx->physical_, index, ctx->queue_family_);
  ctx->info_.shader_int64 = h.shader_int64_enabled;
  ctx->initCommon(options);
  return ctx;
}

void Context::initCommon(const ContextOptions& options) {
  profiling_ = options.profiling;
  force_staging_ = options.force_staging || envFlag("NVD_FORCE_STAGING");
  memory_budget_ = options.memory_budget;
  if (!memory_budget_)
    if (const char* env = std::getenv("NVD_DEVICE_MEMORY_BUDGET"); env && *env)
      memory_budget_ = parseMemorySize(env, "NVD_DEVICE_MEMORY_BUDGET");
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_properties_);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queue_family_;
  NVD_VK(vkCreateCommandPool(device_, &pci, nullptr, &command_pool_));
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  NVD_VK(vkCreateFence(device_, &fci, nullptr, &fence_));
  VkPipelineCacheCreateInfo cci{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  NVD_VK(vkCreatePipelineCache(device_, &cci, nullptr, &pipeline_cache_));
}

Context::~Context() {
  if (device_) vkDeviceWaitIdle(device_);
  if (device_) releaseKeptMemory();
  pipelines_.clear();
  if (pipeline_cache_) vkDestroyPipelineCache(device_, pipeline_cache_, nullptr);
  if (fence_) vkDestroyFence(device_, fence_, nullptr);
  if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
  if (!owns_device_) return;  // borrowed handles belong to the application
  if (device_) vkDestroyDevice(device_, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

const Pipeline& Context::pipeline(const PipelineDesc& desc) {
  std::lock_guard<std::mutex> lock(pipelines_mutex_);
  auto key = desc.key();
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return *it->second;
  auto p = std::make_unique<Pipeline>(*this, desc, pipeline_cache_);
  const Pipeline& ref = *p;
  pipelines_.emplace(key, std::move(p));
  return ref;
}

size_t Context::pipelineCount() const {
  std::lock_guard<std::mutex> lock(pipelines_mutex_);
  return pipelines_.size();
}

void Context::submitAndWait(VkCommandBuffer cmd) {
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  NVD_VK(vkResetFences(device_, 1, &fence_));
  NVD_VK(vkQueueSubmit(queue_, 1, &si, fence_));
  NVD_VK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
}

}  // namespace nvd::gpu
