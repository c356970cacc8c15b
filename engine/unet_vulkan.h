#pragma once
// The NVD-Net U-Net on the Vulkan engine: net::UNetBackend over the ops in engine/ops/.
// Built once from a FoldedUNet (pipelines created and weights uploaded in the constructor);
// forward() packs NCDHW patches to pack4, records the whole network into one command buffer
// per chunk of patches, and unpacks the logits. Chunks are sized so that no activation or
// Winograd scratch binding exceeds maxStorageBufferRange or maxTexelBufferElements and the
// activations stay within a memory budget.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/context.h"
#include "engine/memory.h"
#include "engine/ops/conv3d_op.h"
#include "engine/ops/maxpool_op.h"
#include "engine/ops/winograd_conv3d_op.h"
#include "engine/recorder.h"
#include "net/backend.h"

namespace nvd::gpu {

struct VulkanUNetOptions {
  int max_batch = 16;                                // patches per submission at most
  VkDeviceSize activation_budget = VkDeviceSize(1) << 30;  // bytes of activations per submission
  int voxels_per_lane = 0;                           // conv register tile (0 = op default)
  int packs_per_lane = 0;
  // 3x3x3 convs (not reading an upsampled input) whose output edges are all >= this run as
  // Winograd F(4x4x4, 3x3x3) (engine/ops/winograd_conv3d_op.h); 0 keeps every conv direct.
  // 4 (every level of the paper's net) measured best on lavapipe (`nvd-bench unet-layers
  // --winograd-min-edge N`): even at 4^3, one tile per sample, the Winograd layers ran 2-3x
  // faster than direct. The price is memory: Winograd weights are 8x the kernels' (base 16:
  // 169 MB instead of 21, 127 MB of it at the 4^3 level), plus two scratch tensors; 8 keeps
  // the 4^3 level direct.
  int winograd_min_edge = 4;
  int winograd_packs_per_lane = 0;  // output packs per Winograd GEMM lane (0 = op default)
  int winograd_tiles_per_lane = 0;  // tiles per Winograd GEMM lane (0 = op default)
};

struct UNetLayerProfile {
  std::string label;
  double flop_per_patch = 0.0;  // 0 for max-pool
  double milliseconds = 0.0;    // GPU time of the last forward() (profiling contexts only)
  std::map<std::string, double> stage_milliseconds;  // ops of several dispatches: per stage
};

class VulkanUNetBackend : public net::UNetBackend {
 public:
  VulkanUNetBackend(const net::FoldedUNet& net, Context& context, const VulkanUNetOptions& options = {});
  ~VulkanUNetBackend() override;

  std::string name() const override { return "vulkan"; }
  std::string device() const override;
  const net::UNetArchitecture& architecture() const override { return arch_; }
  int maxBatch() const override { return chunk_; }
  // Any count >= 0: larger counts run in chunks of maxBatch().
  void forward(const float* patches, int count, float* logits) override;

  // Per-layer GPU times summed over the chunks of the last forward(); empty without
  // ContextOptions::profiling.
  std::vector<UNetLayerProfile> layerProfile() const;
  int winogradLayerCount() const { return int(winograds_.size()); }

 private:
  struct Tensor {
    ops::PackedShape shape;
    const Buffer* buffer = nullptr;
  };
  struct Step {  // one op of the network in execution order
    std::string label;
    const ops::Conv3dOp* conv = nullptr;
    const ops::MaxPoolOp* pool = nullptr;
    int a = -1, b = -1, residual = -1, output = -1;  // tensor indices
    const ops::WinogradConv3dOp* winograd = nullptr;  // instead of conv
  };
  int addTensor(const ops::PackedShape& shape);
  void addConv(const std::string& label, const net::ConvLayer& layer, const ops::Conv3dSpec& spec, int a, int b,
               int residual);
  // Bytes of the shared (transformed, products) scratch pair for `batch` patches.
  std::pair<VkDeviceSize, VkDeviceSize> winogradScratchBytes(uint32_t batch) const;
  void allocateActivations(int batch);
  void runChunk(const float* patches, int count, float* logits);

  Context& ctx_;
  net::UNetArchitecture arch_;
  VulkanUNetOptions options_;
  Arena weights_;
  Arena activations_;
  Recorder recorder_;
  std::vector<std::unique_ptr<ops::Conv3dOp>> convs_;
  std::vector<std::unique_ptr<ops::MaxPoolOp>> pools_;
  std::vector<std::unique_ptr<ops::WinogradConv3dOp>> winograds_;
  std::vector<Tensor> tensors_;
  std::vector<Step> steps_;
  ops::WinogradScratch winograd_scratch_;  // shared by every Winograd step
  int input_ = -1, logits_ = -1;
  int chunk_ = 1;
  int allocated_batch_ = 0;
  std::vector<float> staging_;
  std::vector<UNetLayerProfile> profile_;
};

}  // namespace nvd::gpu
