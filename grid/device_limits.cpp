#include "grid/device_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "engine/context.h"

namespace nvd::grid {

int largestResolution(const gpu::DeviceInfo& device) {
  const uint64_t limit = std::min<uint64_t>(device.max_texel_buffer_elements, device.max_storage_buffer_range);
  int largest = int(std::cbrt(double(limit)));
  while (uint64_t(largest + 1) * (largest + 1) * (largest + 1) <= limit) ++largest;
  while (largest > 0 && uint64_t(largest) * largest * largest > limit) --largest;
  return largest;
}

void printDeviceTable(std::FILE* out) {
  const auto devices = gpu::listDevices();
  // max-R: the largest --resolution the device runs (largestResolution, capped by nvd's limit).
  std::fprintf(out, "%-3s %-40s %-10s %-9s %-12s %-6s %s\n", "#", "name", "type", "subgroup", "max-binding", "max-R",
               "driver");
  for (const auto& d : devices)
    std::fprintf(out, "%-3d %-40s %-10s %-9u %-12s %-6d %s\n", d.index, d.name.c_str(), d.type.c_str(),
                 d.subgroup_size, (std::to_string(d.max_storage_buffer_range >> 20) + " MiB").c_str(),
                 std::min(largestResolution(d), kMaxResolution), d.driver.c_str());
  std::fprintf(out, "choose one with --device N or NVD_DEVICE=N (default: discrete > integrated > CPU)\n");
}

void checkResolution(int resolution) {
  if (resolution < kMinResolution || resolution > kMaxResolution)
    throw Error("resolution: " + std::to_string(resolution) + " is outside " + std::to_string(kMinResolution) + ".." +
                std::to_string(kMaxResolution));
}

}  // namespace nvd::grid
