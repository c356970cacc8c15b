#pragma once
// A compute pipeline built from an embedded SPIR-V module. Static sizes are specialization
// constants (constant_id i gets spec[i]), so the shader compiler sees them as constants and
// can unroll; dynamic values go in push constants. Each distinct pipeline costs a compile,
// on lavapipe an LLVM JIT at its first dispatch (up to about 2 s for the Winograd input
// transform) that only the Mesa shader cache remembers between runs: so the Winograd conv's
// shapes, which only enter its index arithmetic, are push constants and its layers share
// pipelines.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace nvd::gpu {

class Context;

struct PipelineDesc {
  std::string shader;                      // file name under shaders/ without .comp
  std::vector<uint32_t> spec;              // constant_id i <- spec[i]
  std::vector<VkDescriptorType> bindings;  // binding i's type (storage/uniform buffer, storage/uniform texel buffer)
  // The view format of texel binding i; where this is shorter or holds VK_FORMAT_UNDEFINED, vec4
  // texels (R32G32B32A32_SFLOAT). 32-bit formats bind grids of one value per voxel beyond
  // maxStorageBufferRange, since maxTexelBufferElements counts texels, not bytes.
  std::vector<VkFormat> texel_formats;
  uint32_t push_constant_bytes = 0;

  std::string key() const;
  VkFormat texelFormat(size_t binding) const;
};

// Bytes per texel of the formats texel bindings may use (R32G32B32A32_SFLOAT, R32_SFLOAT,
// R32_UINT, R32_SINT); throws nvd::Error for any other.
uint32_t texelBytes(VkFormat format);

inline uint32_t specFloat(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

class Pipeline {
 public:
  Pipeline(Context& context, const PipelineDesc& desc, VkPipelineCache cache);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout setLayout() const { return set_layout_; }
  const PipelineDesc& desc() const { return desc_; }

 private:
  Context& ctx_;
  PipelineDesc desc_;
  VkShaderModule module_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

// The SPIR-V words of an embedded shader; throws nvd::Error for an unknown name.
std::vector<uint32_t> shaderCode(const std::string& name);

}  // namespace nvd::gpu
