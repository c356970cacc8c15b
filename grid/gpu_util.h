#pragma once
// Small helpers every grid op uses on the engine: pipeline lookup for grid shaders, 1-D
// dispatches spread over 2-D workgroup grids (65535 per dimension), and an exclusive prefix
// sum on the device.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/context.h"
#include "engine/memory.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"

namespace nvd::grid {

constexpr uint32_t kWorkgroupSize = 64;

// How a grid shader binds each buffer: a storage buffer, or a storage texel buffer of one
// 32-bit value or one vec4 per texel. Grids of one 32-bit value per voxel use texels, so they
// still bind beyond maxStorageBufferRange (lavapipe: 128 MiB, R <= 322):
// maxTexelBufferElements counts texels (128 Mi there, R <= 512). Vec4 texels are the cheap
// per-lane loads of llvmpipe (the UDF's primitives).
enum class GridBinding { Storage, UintTexels, IntTexels, FloatTexels, Vec4Texels };

const gpu::Pipeline& gridPipeline(gpu::Context& context, const std::string& shader, std::vector<uint32_t> spec,
                                  const std::vector<GridBinding>& bindings, uint32_t push_bytes);
// A shader with storage-buffer bindings only.
const gpu::Pipeline& storagePipeline(gpu::Context& context, const std::string& shader, std::vector<uint32_t> spec,
                                     size_t bindings, uint32_t push_bytes);

// Dispatches ceil(invocations / workgroup_size) workgroups (shaders use
// linearInvocationIndex() from shaders/cells_dispatch.glsl and bound-check themselves).
void dispatchLinear(gpu::Recorder& recorder, const gpu::Pipeline& pipeline, const std::vector<gpu::Binding>& bindings,
                    const void* push, uint32_t push_bytes, uint64_t invocations, const char* label,
                    uint32_t workgroup_size = kWorkgroupSize);

// prefix[i] = sum of values[0..i) for i <= count (count + 1 entries). `scratch` receives the
// chunk sums; the recorder inserts the barriers between the three passes.
// Chunk length for chunked passes over `count` items: at least 256, and few enough chunks
// (<= 32768) for the serial top-level scan (lavapipe ends loops after 65535 iterations).
uint32_t scanChunkLength(uint64_t count);

void recordExclusiveScan(gpu::Context& context, gpu::Recorder& recorder, gpu::Arena& scratch,
                         const gpu::BufferRange& values, const gpu::BufferRange& prefix, uint32_t count);

// Bytes of a binding holding n elements of `element_bytes`, refused with one line naming
// `what` when it exceeds the device's maxStorageBufferRange.
uint64_t checkedBindingBytes(const gpu::Context& context, uint64_t n, uint64_t element_bytes, const std::string& what);

// Throws one line naming `what` when a texel-buffer binding of `texels` texels exceeds the
// device's maxTexelBufferElements.
void checkTexelBinding(const gpu::Context& context, uint64_t texels, const std::string& what);

// Submits and, when the context profiles and NVD_GRID_PROFILE is set, prints per-op GPU
// times to stderr (how the grid benchmarks are broken down).
void submitAndReport(gpu::Recorder& recorder, const gpu::Context& context);

}  // namespace nvd::grid
