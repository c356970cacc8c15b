#pragma once
// Vulkan calls that fail become nvd::Error with the call and the VkResult named, so an
// out-of-memory or lost device reaches the user as one line instead of a crash.
#include <vulkan/vulkan.h>

#include <string>

namespace nvd::gpu {

const char* resultName(VkResult result);
[[noreturn]] void throwVulkanError(const char* call, VkResult result);

}  // namespace nvd::gpu

#define NVD_VK(call)                                                   \
  do {                                                                 \
    VkResult nvd_vk_result_ = (call);                                  \
    if (nvd_vk_result_ != VK_SUCCESS) ::nvd::gpu::throwVulkanError(#call, nvd_vk_result_); \
  } while (0)
