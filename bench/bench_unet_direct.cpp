// `nvd-bench unet` runner "vulkan_direct": the Vulkan U-Net backend with every conv on the
// direct path (no Winograd), timed in the same run as "vulkan" (the backend's defaults,
// Winograd F(4x4x4, 3x3x3) at edges >= 8) so that the two compare on the same machine load.
#include <memory>

#include "bench/unet_runners.h"
#include "engine/context.h"
#include "engine/unet_vulkan.h"

namespace nvd::bench {
namespace {

class OwningDirectBackend : public net::UNetBackend {
 public:
  OwningDirectBackend(const net::FoldedUNet& net, const gpu::VulkanUNetOptions& options)
      : context_(gpu::Context::create(gpu::ContextOptions{})), backend_(net, *context_, options) {}
  std::string name() const override { return "vulkan_direct"; }
  std::string device() const override { return backend_.device(); }
  const net::UNetArchitecture& architecture() const override { return backend_.architecture(); }
  int maxBatch() const override { return backend_.maxBatch(); }
  void forward(const float* patches, int count, float* logits) override { backend_.forward(patches, count, logits); }

 private:
  std::unique_ptr<gpu::Context> context_;
  gpu::VulkanUNetBackend backend_;
};

const UNetRunnerRegistrar direct_runner({"vulkan_direct", [](const UNetRunnerContext& ctx, std::string& why)
                                                                  -> std::unique_ptr<net::UNetBackend> {
                                             try {
                                               gpu::VulkanUNetOptions options;
                                               options.winograd_min_edge = 0;
                                               return std::make_unique<OwningDirectBackend>(ctx.folded, options);
                                             } catch (const std::exception& e) {
                                               why = e.what();
                                               return nullptr;
                                             }
                                           }});

}  // namespace
}  // namespace nvd::bench
