#include "engine/pipeline.h"

#include <map>
#include <utility>

#include "core/error.h"
#include "engine/context.h"
#include "engine/vk_check.h"

namespace nvd::gpu {

const std::map<std::string, std::pair<const uint32_t*, size_t>>& embeddedShaders();

std::vector<uint32_t> shaderCode(const std::string& name) {
  const auto& all = embeddedShaders();
  auto it = all.find(name);
  if (it == all.end()) throw Error("no embedded shader named '" + name + "'");
  return std::vector<uint32_t>(it->second.first, it->second.first + it->second.second);
}

std::string PipelineDesc::key() const {
  std::string k = shader + "|";
  for (auto v : spec) k += std::to_string(v) + ",";
  k += "|";
  for (auto b : bindings) k += std::to_string(int(b)) + ",";
  k += "|";
  for (auto f : texel_formats) k += std::to_string(int(f)) + ",";
  k += "|" + std::to_string(push_constant_bytes);
  return k;
}

VkFormat PipelineDesc::texelFormat(size_t binding) const {
  const VkFormat f = binding < texel_formats.size() ? texel_formats[binding] : VK_FORMAT_UNDEFINED;
  return f == VK_FORMAT_UNDEFINED ? VK_FORMAT_R32G32B32A32_SFLOAT : f;
}

uint32_t texelBytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return 16;
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_R32_SINT:
      return 4;
    default:
      throw Error("engine: texel format " + std::to_string(int(format)) + " is not one nvd binds");
  }
}

Pipeline::Pipeline(Context& context, const PipelineDesc& desc, VkPipelineCache cache) : ctx_(context), desc_(desc) {
  VkDevice dev = ctx_.device();
  const auto& all = embeddedShaders();
  auto it = all.find(desc.shader);
  if (it == all.end()) throw Error("no embedded shader named '" + desc.shader + "'");
  VkShaderModuleCreateInfo smci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  smci.codeSize = it->second.second * sizeof(uint32_t);
  smci.pCode = it->second.first;
  NVD_VK(vkCreateShaderModule(dev, &smci, nullptr, &module_));

  std::vector<VkDescriptorSetLayoutBinding> bindings(desc.bindings.size());
  for (size_t i = 0; i < bindings.size(); ++i) {
    bindings[i].binding = uint32_t(i);
    bindings[i].descriptorType = desc.bindings[i];
    bindings[i].descriptorCount = 1;
    bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  VkDescriptorSetLayoutCreateInfo dslci{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dslci.bindingCount = uint32_t(bindings.size());
  dslci.pBindings = bindings.data();
  NVD_VK(vkCreateDescriptorSetLayout(dev, &dslci, nullptr, &set_layout_));

  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, desc.push_constant_bytes};
  VkPipelineLayoutCreateInfo plci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &set_layout_;
  plci.pushConstantRangeCount = desc.push_constant_bytes ? 1 : 0;
  plci.pPushConstantRanges = &push;
  NVD_VK(vkCreatePipelineLayout(dev, &plci, nullptr, &layout_));

  std::vector<VkSpecializationMapEntry> entries(desc.spec.size());
  for (size_t i = 0; i < entries.size(); ++i) entries[i] = {uint32_t(i), uint32_t(i * 4), 4};
  VkSpecializationInfo si{};
  si.mapEntryCount = uint32_t(entries.size());
  si.pMapEntries = entries.data();
  si.dataSize = desc.spec.size() * 4;
  si.pData = desc.spec.data();

  VkComputePipelineCreateInfo cpci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  cpci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  cpci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cpci.stage.module = module_;
  cpci.stage.pName = "main";
  cpci.stage.pSpecializationInfo = desc.spec.empty() ? nullptr : &si;
  cpci.layout = layout_;
  NVD_VK(vkCreateComputePipelines(dev, cache, 1, &cpci, nullptr, &pipeline_));
}

Pipeline::~Pipeline() {
  VkDevice dev = ctx_.device();
  if (pipeline_) vkDestroyPipeline(dev, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(dev, layout_, nullptr);
  if (set_layout_) vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
  if (module_) vkDestroyShaderModule(dev, module_, nullptr);
}

}  // namespace nvd::gpu
