#pragma once
// Records dispatches into one command buffer and inserts the barriers itself: it tracks the
// buffer ranges touched since the last barrier and, before a dispatch that would read what
// was written (or overwrite what was read or written), emits a compute->compute memory
// barrier. Callers never write barriers (Kompute's failure mode is leaving it to them).
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "engine/memory.h"

namespace nvd::gpu {

class Context;
class Pipeline;

enum class Access { Read, Write, ReadWrite };

struct Binding {
  BufferRange range;
  Access access = Access::Read;
};

struct OpTiming {
  std::string label;
  double milliseconds = 0.0;
};

// An op of several dispatches labels them "<op label>/<stage>" (a single dispatch: just the op
// label), so that timings sum per op and can still be shown per stage.
struct StageLabel {
  std::string op, stage;  // stage empty for a single-dispatch op
};
inline StageLabel splitStageLabel(const std::string& label) {
  const size_t slash = label.find('/');
  if (slash == std::string::npos) return {label, ""};
  return {label.substr(0, slash), label.substr(slash + 1)};
}

class Recorder {
 public:
  explicit Recorder(Context& context);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // groups: workgroup counts; each must be within the device's maxComputeWorkGroupCount.
  // A binding of texel-buffer type (uniform or storage) is viewed in its pipeline's texel
  // format (PipelineDesc::texel_formats, vec4 by default): on llvmpipe a texelFetch of a vec4
  // is a vector load, where a storage-buffer load is a branchy per-lane scalar loop
  // (bench/probe: nvd-bench loads).
  void dispatch(const Pipeline& pipeline, const std::vector<Binding>& bindings, const void* push_constants,
                uint32_t push_bytes, uint32_t groups_x, uint32_t groups_y = 1, uint32_t groups_z = 1,
                const char* label = nullptr);
  void fill(const Buffer& buffer, uint32_t value, VkDeviceSize offset = 0, VkDeviceSize bytes = VK_WHOLE_SIZE);
  void copy(const Buffer& src, const Buffer& dst, VkDeviceSize bytes, VkDeviceSize src_offset = 0,
            VkDeviceSize dst_offset = 0);

  // Ends the command buffer, submits it, waits, and makes device writes visible to the host.
  // The recorder can be used again afterwards.
  void submitAndWait();

  // Per-op GPU times of the last submission (only when the context has profiling on).
  const std::vector<OpTiming>& timings() const { return timings_; }
  size_t dispatchCount() const { return dispatches_; }
  size_t barrierCount() const { return barriers_; }

 private:
  struct Touched {
    VkBuffer buffer;
    VkDeviceSize begin, end;
    bool write;
  };
  void begin();
  bool conflicts(const Touched& access) const;
  void track(const std::vector<Touched>& accesses);
  VkDescriptorSet allocateSet(VkDescriptorSetLayout layout);
  void timestamp(const char* label);

  Context& ctx_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  bool recording_ = false;
  std::vector<VkDescriptorPool> pools_;
  std::vector<VkBufferView> views_;  // of the recorded commands; destroyed once they ran
  size_t pool_cursor_ = 0;
  std::vector<Touched> touched_;
  VkQueryPool queries_ = VK_NULL_HANDLE;
  uint32_t query_count_ = 0;
  std::vector<std::string> query_labels_;
  std::vector<OpTiming> timings_;
  size_t dispatches_ = 0;
  size_t barriers_ = 0;
};

}  // namespace nvd::gpu
