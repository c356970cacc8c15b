// An application creates its own Vulkan instance/device/queue (with validation), hands them
// to the engine, runs work, destroys the engine, and then still owns working handles that it
// destroys itself — with zero validation errors from start to end.
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdio>
#include <vector>

#include "engine/context.h"
#include "engine/memory.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace {
std::atomic<int> app_errors{0};
VKAPI_ATTR VkBool32 VKAPI_CALL appCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                           VkDebugUtilsMessageTypeFlagsEXT,
                                           const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++app_errors;
    std::fprintf(stderr, "app validation error: %s\n", data->pMessage);
  }
  return VK_FALSE;
}
}  // namespace

TEST(EngineBorrow, UsesAndNeverDestroysBorrowedHandles) {
  VkDebugUtilsMessengerCreateInfoEXT mci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  mci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
  mci.pfnUserCallback = appCallback;
  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &mci;

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_2;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* ext = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pNext = &features;
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = 1;
  ici.ppEnabledLayerNames = &layer;
  ici.enabledExtensionCount = 1;
  ici.ppEnabledExtensionNames = &ext;
  VkInstance instance;
  ASSERT_EQ(vkCreateInstance(&ici, nullptr, &instance), VK_SUCCESS);
  auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  VkDebugUtilsMessengerEXT messenger;
  ASSERT_EQ(createMessenger(instance, &mci, nullptr, &messenger), VK_SUCCESS);

  uint32_t n = 0;
  vkEnumeratePhysicalDevices(instance, &n, nullptr);
  ASSERT_GT(n, 0u);
  std::vector<VkPhysicalDevice> pds(n);
  vkEnumeratePhysicalDevices(instance, &n, pds.data());
  VkPhysicalDevice pd = pds[0];
  uint32_t nq = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, nullptr);
  std::vector<VkQueueFamilyProperties> qf(nq);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &nq, qf.data());
  uint32_t family = 0;
  while (family < nq && !(qf[family].queueFlags & VK_QUEUE_COMPUTE_BIT)) ++family;
  ASSERT_LT(family, nq);
  float prio = 1.f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &prio;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  VkDevice device;
  ASSERT_EQ(vkCreateDevice(pd, &dci, nullptr, &device), VK_SUCCESS);
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);

  {
    auto ctx = nvd::gpu::Context::borrow({instance, pd, device, queue, family});
    EXPECT_FALSE(ctx->ownsDevice());
    EXPECT_FALSE(ctx->info().shader_int64);  // the application did not say it enabled shaderInt64
    nvd::gpu::Arena arena(*ctx, nvd::gpu::MemoryClass::Activations);
    const size_t count = 256;
    std::vector<float> x(count, 2.f), y(count, 1.f);
    const auto& bx = arena.allocate(count * 4);
    const auto& by = arena.allocate(count * 4);
    nvd::gpu::upload(*ctx, bx, x.data(), count * 4);
    nvd::gpu::upload(*ctx, by, y.data(), count * 4);
    nvd::gpu::PipelineDesc d;
    d.shader = "vector_axpy";
    d.spec = {64, nvd::gpu::specFloat(3.f)};
    d.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
    d.push_constant_bytes = 4;
    nvd::gpu::Recorder rec(*ctx);
    uint32_t c = count;
    rec.dispatch(ctx->pipeline(d), {{bx, nvd::gpu::Access::Read}, {by, nvd::gpu::Access::ReadWrite}}, &c, 4, count / 64);
    rec.submitAndWait();
    nvd::gpu::download(*ctx, by, y.data(), count * 4);
    for (float v : y) EXPECT_FLOAT_EQ(v, 7.f);
  }

  // The handles are still ours and still work.
  EXPECT_EQ(vkDeviceWaitIdle(device), VK_SUCCESS);
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = 64;
  bci.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer probe;
  EXPECT_EQ(vkCreateBuffer(device, &bci, nullptr, &probe), VK_SUCCESS);
  vkDestroyBuffer(device, probe, nullptr);
  vkDestroyDevice(device, nullptr);
  auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  destroyMessenger(instance, messenger, nullptr);
  vkDestroyInstance(instance, nullptr);
  EXPECT_EQ(app_errors.load(), 0);
}
