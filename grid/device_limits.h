#pragma once
// What grid size a Vulkan device runs, and the device table `nvd devices` and
// `nvd-bench devices` print. Here rather than in pipeline/ so that binaries without
// OpenCASCADE (the GPU kit, bench/gpu/) list devices the same way nvd does.
#include <cstdio>

namespace nvd::gpu {
struct DeviceInfo;
}

namespace nvd::grid {

// Grid nodes per axis: below 16 no cell survives the band; above 1024 the UDF grid alone is
// 16 GiB.
constexpr int kMinResolution = 16;
constexpr int kMaxResolution = 1024;

// Throws nvd::Error ("resolution: R is outside 16..1024") outside that range: what
// `nvd reconstruct --resolution`, the Python module and `nvd-bench stages` accept.
void checkResolution(int resolution);

// The largest R a device runs: hole filling and the components bind the whole R^3 grid at
// once (the UDF works in slabs), its 32-bit values as texel buffers (maxTexelBufferElements)
// and its byte masks as storage buffers (maxStorageBufferRange). 512 on lavapipe.
int largestResolution(const gpu::DeviceInfo& device);

// One line per Vulkan device (index, name, type, subgroup, max binding, max R, driver) and a
// line on how to choose one.
void printDeviceTable(std::FILE* out);

}  // namespace nvd::grid
