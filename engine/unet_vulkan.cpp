#include "engine/unet_vulkan.h"

#include <algorithm>
#include <map>

#include "core/error.h"

namespace nvd::gpu {

namespace {
constexpr int kEdge = net::kPatchSize;
}

VulkanUNetBackend::VulkanUNetBackend(const net::FoldedUNet& net, Context& context, const VulkanUNetOptions& options)
    : ctx_(context), arch_(net.architecture), options_(options), weights_(context, MemoryClass::Weights),
      activations_(context, MemoryClass::Activations), recorder_(context) {
  arch_.validate("vulkan backend");
  if (int(net.encoder.size()) != arch_.depth || int(net.up.size()) != arch_.depth ||
      int(net.decoder.size()) != arch_.depth)
    throw Error("vulkan backend: the folded network has fewer levels than its architecture (" + arch_.describe() + ")");
  if (options.max_batch < 1) throw Error("vulkan backend: max_batch must be >= 1");

  auto spec = [&](int edge, int a_channels, ops::Epilogue act) {
    ops::Conv3dSpec s;
    s.depth = s.height = s.width = edge;
    s.a_channels = a_channels;
    s.activation = act;
    s.voxels_per_lane = options.voxels_per_lane;
    s.packs_per_lane = options.packs_per_lane;
    return s;
  };
  const ops::Epilogue relu = ops::Epilogue::ReLU;

  input_ = addTensor({arch_.input_channels, kEdge, kEdge, kEdge});
  std::vector<int> skips;  // skips[0]: stem output; skips[i+1]: pooled output of encoder block i
  skips.push_back(addTensor({arch_.levelChannels(0), kEdge, kEdge, kEdge}));
  addConv("stem", net.stem, spec(kEdge, arch_.input_channels, relu), input_, -1, -1);
  steps_.back().output = skips.front();
  for (int i = 0; i < arch_.depth; ++i) {
    const int edge = kEdge >> i, out = arch_.levelChannels(i + 1);
    const std::string level = "enc" + std::to_string(i);
    const int first = addTensor({out, edge, edge, edge});
    addConv(level + ".conv1", net.encoder[size_t(i)].first, spec(edge, arch_.levelChannels(i), relu), skips.back(),
            -1, -1);
    steps_.back().output = first;
    const int second = addTensor({out, edge, edge, edge});
    ops::Conv3dSpec s2 = spec(edge, out, relu);
    s2.residual = true;
    addConv(level + ".conv2", net.encoder[size_t(i)].second, s2, first, -1, first);
    steps_.back().output = second;
    pools_.push_back(std::make_unique<ops::MaxPoolOp>(ctx_, tensors_[size_t(second)].shape));
    const int pooled = addTensor(pools_.back()->outputShape());
    steps_.push_back({level + ".pool", nullptr, pools_.back().get(), second, -1, -1, pooled});
    skips.push_back(pooled);
  }

  int x = skips.back();
  for (int i = arch_.depth - 1; i >= 0; --i) {
    const int edge = kEdge >> i, channels = arch_.levelChannels(i);
    const std::string level = "dec" + std::to_string(i);
    ops::Conv3dSpec up = spec(edge, arch_.levelChannels(i + 1), relu);
    up.a_upsampled = true;
    const int up_out = addTensor({channels, edge, edge, edge});
    addConv(level + ".up", net.up[size_t(i)], up, x, -1, -1);
    steps_.back().output = up_out;
    ops::Conv3dSpec c1 = spec(edge, channels, relu);
    c1.b_channels = tensors_[size_t(skips[size_t(i)])].shape.channels;
    const int first = addTensor({channels, edge, edge, edge});
    addConv(level + ".conv1", net.decoder[size_t(i)].first, c1, up_out, skips[size_t(i)], -1);
    steps_.back().output = first;
    ops::Conv3dSpec c2 = spec(edge, channels, relu);
    c2.residual = true;
    const int second = addTensor({channels, edge, edge, edge});
    addConv(level + ".conv2", net.decoder[size_t(i)].second, c2, first, -1, first);
    steps_.back().output = second;
    x = second;
  }
  logits_ = addTensor({arch_.output_channels, kEdge, kEdge, kEdge});
  addConv("head", net.head, spec(kEdge, arch_.levelChannels(0), ops::Epilogue::None), x, -1, -1);
  steps_.back().output = logits_;

  // Chunk size: every tensor and Winograd scratch binding within maxStorageBufferRange and
  // (the convs read through texel buffers) maxTexelBufferElements, all activations within the
  // budget.
  const DeviceInfo& info = ctx_.info();
  const VkDeviceSize max_range =
      std::min(info.max_storage_buffer_range, VkDeviceSize(info.max_texel_buffer_elements) * 16);
  auto bytesFor = [&](uint32_t batch) {
    VkDeviceSize largest = 0, total = 0;
    for (const Tensor& t : tensors_) {
      largest = std::max(largest, t.shape.bytesPerSample() * batch);
      total += t.shape.bytesPerSample() * batch + 256;
    }
    const auto [transformed, products] = winogradScratchBytes(batch);
    return std::make_pair(std::max({largest, transformed, products}), total + transformed + products);
  };
  if (bytesFor(1).first > max_range)
    throw Error("vulkan backend: one patch's activations exceed the device's storage or texel buffer range");
  chunk_ = 1;
  while (chunk_ < options.max_batch) {
    const auto [largest, total] = bytesFor(uint32_t(chunk_ + 1));
    if (largest > max_range || total > options.activation_budget) break;
    ++chunk_;
  }
}

VulkanUNetBackend::~VulkanUNetBackend() = default;

std::string VulkanUNetBackend::device() const {
  const DeviceInfo& info = ctx_.info();
  return info.name + " (" + info.type + ", " + info.driver + ")";
}

int VulkanUNetBackend::addTensor(const ops::PackedShape& shape) {
  tensors_.push_back({shape, nullptr});
  return int(tensors_.size()) - 1;
}

void VulkanUNetBackend::addConv(const std::string& label, const net::ConvLayer& layer, const ops::Conv3dSpec& spec,
                                int a, int b, int residual) {
  const int min_edge = std::min({spec.depth, spec.height, spec.width});
  if (options_.winograd_min_edge > 0 && min_edge >= options_.winograd_min_edge &&
      ops::WinogradConv3dOp::supports(layer, spec)) {
    ops::Conv3dSpec winograd_spec = spec;
    winograd_spec.packs_per_lane = options_.winograd_packs_per_lane;
    winograds_.push_back(std::make_unique<ops::WinogradConv3dOp>(ctx_, weights_, layer, winograd_spec,
                                                                 options_.winograd_tiles_per_lane));
    steps_.push_back({label, nullptr, nullptr, a, b, residual, -1, winograds_.back().get()});
    return;
  }
  convs_.push_back(std::make_unique<ops::Conv3dOp>(ctx_, weights_, layer, spec));
  steps_.push_back({label, convs_.back().get(), nullptr, a, b, residual, -1});
}

std::pair<VkDeviceSize, VkDeviceSize> VulkanUNetBackend::winogradScratchBytes(uint32_t batch) const {
  VkDeviceSize transformed = 0, products = 0;
  for (const auto& w : winograds_) {
    transformed = std::max(transformed, w->transformedBytes(batch));
    products = std::max(products, w->productBytes(batch));
  }
  return {transformed, products};
}

void VulkanUNetBackend::allocateActivations(int batch) {
  if (batch <= allocated_batch_) return;
  activations_.reset();
  for (Tensor& t : tensors_) t.buffer = &activations_.allocate(t.shape.bytesPerSample() * VkDeviceSize(batch));
  const auto [transformed, products] = winogradScratchBytes(uint32_t(batch));
  if (transformed) winograd_scratch_ = {activations_.allocate(transformed), activations_.allocate(products)};
  allocated_batch_ = batch;
}

void VulkanUNetBackend::forward(const float* patches, int count, float* logits) {
  if (count < 0) throw Error("vulkan backend: negative patch count");
  if (count > 0 && (!patches || !logits)) throw Error("vulkan backend: null patch or logit pointer");
  profile_.clear();
  const size_t in_floats = size_t(arch_.input_channels) * net::kPatchVoxels;
  const size_t out_floats = size_t(arch_.output_channels) * net::kPatchVoxels;
  for (int first = 0; first < count; first += chunk_) {
    const int n = std::min(chunk_, count - first);
    runChunk(patches + size_t(first) * in_floats, n, logits + size_t(first) * out_floats);
  }
}

void VulkanUNetBackend::runChunk(const float* patches, int count, float* logits) {
  allocateActivations(count);
  const Tensor& input = tensors_[size_t(input_)];
  const Tensor& output = tensors_[size_t(logits_)];
  const size_t in_packed = input.shape.floatsPerSample(), out_packed = output.shape.floatsPerSample();
  const size_t in_floats = size_t(arch_.input_channels) * net::kPatchVoxels;
  const size_t out_floats = size_t(arch_.output_channels) * net::kPatchVoxels;

  staging_.resize(std::max(in_packed, out_packed) * size_t(count));
  for (int n = 0; n < count; ++n)
    ops::packNcdhw(patches + size_t(n) * in_floats, input.shape, staging_.data() + size_t(n) * in_packed);
  upload(ctx_, *input.buffer, staging_.data(), in_packed * count * sizeof(float));

  const uint32_t batch = uint32_t(count);
  auto range = [&](int tensor) {
    const Tensor& t = tensors_[size_t(tensor)];
    return BufferRange(*t.buffer, 0, t.shape.bytesPerSample() * batch);
  };
  for (const Step& s : steps_) {
    if (s.conv || s.winograd) {
      ops::Conv3dIo io;
      io.a = range(s.a);
      if (s.b >= 0) io.b = range(s.b);
      if (s.residual >= 0) io.residual = range(s.residual);
      io.output = range(s.output);
      if (s.winograd)
        s.winograd->record(recorder_, io, winograd_scratch_, batch, s.label);
      else
        s.conv->record(recorder_, io, batch, s.label);
    } else {
      s.pool->record(recorder_, range(s.a), range(s.output), batch, s.label);
    }
  }
  recorder_.submitAndWait();

  download(ctx_, *output.buffer, staging_.data(), out_packed * count * sizeof(float));
  for (int n = 0; n < count; ++n)
    ops::unpackNcdhw(staging_.data() + size_t(n) * out_packed, output.shape, logits + size_t(n) * out_floats);

  // Accumulate GPU time per step label, and per stage for ops of several dispatches.
  if (profile_.empty())
    for (const Step& s : steps_)
      profile_.push_back(
          {s.label, s.conv ? s.conv->flopPerSample() : s.winograd ? s.winograd->flopPerSample() : 0.0, 0.0, {}});
  std::map<std::string, double> ms;
  std::map<std::string, std::map<std::string, double>> stage_ms;
  for (const OpTiming& t : recorder_.timings()) {
    const StageLabel l = splitStageLabel(t.label);
    ms[l.op] += t.milliseconds;
    if (!l.stage.empty()) stage_ms[l.op][l.stage] += t.milliseconds;
  }
  for (UNetLayerProfile& p : profile_) {
    p.milliseconds += ms[p.label];
    for (const auto& [stage, v] : stage_ms[p.label]) p.stage_milliseconds[stage] += v;
  }
}

std::vector<UNetLayerProfile> VulkanUNetBackend::layerProfile() const {
  if (!ctx_.profiling()) return {};
  return profile_;
}

}  // namespace nvd::gpu
