#include <chrono>
#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <vector>

#include "core/error.h"
#include "engine/memory.h"
#include "engine/pipeline.h"
#include "engine/recorder.h"
#include "tests/support/gpu_test.h"

using namespace nvd;
using namespace nvd::gpu;

namespace {

class EngineCore : public nvd::testing::GpuTest {
 protected:
  const Pipeline& axpy(float alpha) {
    PipelineDesc d;
    d.shader = "vector_axpy";
    d.spec = {64, specFloat(alpha)};
    d.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
    d.push_constant_bytes = 4;
    return context().pipeline(d);
  }
};

std::vector<float> randomVector(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

}  // namespace

TEST_F(EngineCore, DeviceInfoIsFilled) {
  const auto& info = context().info();
  EXPECT_FALSE(info.name.empty());
  EXPECT_GT(info.subgroup_size, 0u);
  EXPECT_GE(info.max_storage_buffer_range, 1u << 20);
  EXPECT_FALSE(listDevices().empty());
  // An engine-created device enables shaderInt64 exactly where the device has it.
  VkPhysicalDeviceFeatures features{};
  vkGetPhysicalDeviceFeatures(context().physicalDevice(), &features);
  EXPECT_EQ(info.shader_int64, features.shaderInt64 == VK_TRUE);
}

TEST_F(EngineCore, UploadDownloadRoundTrip) {
  Arena arena(context(), MemoryClass::Activations);
  auto data = randomVector(1001, 1);
  const Buffer& b = arena.allocate(data.size() * 4);
  upload(context(), b, data.data(), data.size() * 4);
  std::vector<float> back(data.size());
  download(context(), b, back.data(), back.size() * 4);
  EXPECT_EQ(data, back);
  EXPECT_THROW(upload(context(), b, data.data(), data.size() * 4, 8), nvd::Error);
}

TEST_F(EngineCore, StagingArenaIsHostVisible) {
  Arena staging(context(), MemoryClass::Staging);
  EXPECT_NE(staging.allocate(64).mapped, nullptr);
}

TEST_F(EngineCore, SpecializedAxpyMatchesCpu) {
  const size_t n = 1000;  // not a multiple of the workgroup size
  auto x = randomVector(n, 2), y = randomVector(n, 3);
  Arena arena(context(), MemoryClass::Activations);
  const Buffer& bx = arena.allocate(n * 4);
  const Buffer& by = arena.allocate(n * 4);
  upload(context(), bx, x.data(), n * 4);
  upload(context(), by, y.data(), n * 4);
  Recorder rec(context());
  uint32_t count = n;
  rec.dispatch(axpy(2.5f), {{bx, Access::Read}, {by, Access::ReadWrite}}, &count, 4, (n + 63) / 64);
  rec.submitAndWait();
  std::vector<float> out(n);
  download(context(), by, out.data(), n * 4);
  for (size_t i = 0; i < n; ++i) EXPECT_FLOAT_EQ(out[i], 2.5f * x[i] + y[i]) << i;
}

// Dependent dispatches on the same buffer: the recorder must insert the barriers itself,
// or synchronization validation reports a hazard and the fixture fails the test.
TEST_F(EngineCore, ChainedDispatchesGetBarriers) {
  const size_t n = 4096;
  auto x = randomVector(n, 4);
  std::vector<float> y(n, 0.f);
  Arena arena(context(), MemoryClass::Activations);
  const Buffer& bx = arena.allocate(n * 4);
  const Buffer& by = arena.allocate(n * 4);
  upload(context(), bx, x.data(), n * 4);
  upload(context(), by, y.data(), n * 4);
  Recorder rec(context());
  uint32_t count = n;
  for (int k = 0; k < 5; ++k)
    rec.dispatch(axpy(1.0f), {{bx, Access::Read}, {by, Access::ReadWrite}}, &count, 4, n / 64);
  rec.fill(bx, 0);  // write after read: needs a barrier too
  rec.dispatch(axpy(1.0f), {{bx, Access::Read}, {by, Access::ReadWrite}}, &count, 4, n / 64);
  EXPECT_EQ(rec.barrierCount(), 6u);
  rec.submitAndWait();
  std::vector<float> out(n);
  download(context(), by, out.data(), n * 4);
  for (size_t i = 0; i < n; ++i) EXPECT_FLOAT_EQ(out[i], 5.0f * x[i]) << i;
}

// Two halves of one buffer bound as separate ranges, as ops do to respect
// maxStorageBufferRange.
TEST_F(EngineCore, SubRangeBindings) {
  const size_t n = 2048, half = n / 2;
  auto x = randomVector(n, 5);
  std::vector<float> y(n, 1.f);
  Arena arena(context(), MemoryClass::Activations);
  const Buffer& bx = arena.allocate(n * 4);
  const Buffer& by = arena.allocate(n * 4);
  upload(context(), bx, x.data(), n * 4);
  upload(context(), by, y.data(), n * 4);
  Recorder rec(context());
  uint32_t count = half;
  for (size_t h = 0; h < 2; ++h)
    rec.dispatch(axpy(-1.f), {{BufferRange(bx, h * half * 4, half * 4), Access::Read},
                              {BufferRange(by, h * half * 4, half * 4), Access::ReadWrite}},
                 &count, 4, half / 64);
  EXPECT_EQ(rec.barrierCount(), 0u) << "disjoint ranges need no barrier";
  rec.submitAndWait();
  std::vector<float> out(n);
  download(context(), by, out.data(), n * 4);
  for (size_t i = 0; i < n; ++i) EXPECT_FLOAT_EQ(out[i], 1.f - x[i]) << i;
}

TEST_F(EngineCore, RejectsOversizedBinding) {
  const auto limit = context().info().max_storage_buffer_range;
  Arena arena(context(), MemoryClass::Activations, 16 << 20);
  const Buffer& bx = arena.allocate(64);
  const Buffer& by = arena.allocate(64);
  Recorder rec(context());
  uint32_t count = 16;
  EXPECT_THROW(rec.dispatch(axpy(1.f), {{BufferRange(bx, 0, limit + 4), Access::Read}, {by, Access::ReadWrite}},
                            &count, 4, 1),
               nvd::Error);
  EXPECT_THROW(rec.dispatch(axpy(1.f), {{bx, Access::Read}}, &count, 4, 1), nvd::Error);
}

// A texel binding is an rgba32f view of its range: texel i of a view at byte offset 16k is
// vec4 k + i of the buffer. A view shorter than one texel, or misaligned, is refused.
TEST_F(EngineCore, TexelBufferViewsReadTheirRange) {
  const uint32_t texels = 100, skip = 7;
  auto data = randomVector(size_t(texels + skip) * 4, 9);
  Arena arena(context(), MemoryClass::Activations);
  const Buffer& source = arena.allocate(data.size() * 4);
  const Buffer& out = arena.allocate(size_t(texels) * 16);
  upload(context(), source, data.data(), data.size() * 4);
  PipelineDesc d;
  d.shader = "texel_copy";
  d.spec = {64};
  d.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  d.push_constant_bytes = 4;
  const Pipeline& copy = context().pipeline(d);
  Recorder rec(context());
  rec.dispatch(copy, {{BufferRange(source, skip * 16, texels * 16), Access::Read}, {out, Access::Write}}, &texels, 4,
               (texels + 63) / 64);
  rec.submitAndWait();
  std::vector<float> back(size_t(texels) * 4);
  download(context(), out, back.data(), back.size() * 4);
  for (size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], data[skip * 4 + i]) << i;

  const VkDeviceSize align = context().info().min_texel_buffer_offset_alignment;
  EXPECT_THROW(rec.dispatch(copy, {{BufferRange(source, 0, 8), Access::Read}, {out, Access::Write}}, &texels, 4, 1),
               nvd::Error);
  if (align > 1) {
    EXPECT_THROW(rec.dispatch(copy, {{BufferRange(source, align / 2, 64), Access::Read}, {out, Access::Write}},
                              &texels, 4, 1),
                 nvd::Error);
  }
}

TEST_F(EngineCore, UnknownShaderIsAnError) {
  PipelineDesc d;
  d.shader = "no_such_shader";
  EXPECT_THROW(context().pipeline(d), nvd::Error);
}

// The discrete-GPU path: no mapped device memory, every transfer through a staging buffer.
TEST_F(EngineCore, StagingPathMatchesMappedPath) {
  ContextOptions options;
  options.validation = true;
  options.force_staging = true;
  auto staged = Context::create(options);
  const size_t n = 777;
  auto x = randomVector(n, 6), y = randomVector(n, 7);
  Arena arena(*staged, MemoryClass::Activations);
  const Buffer& bx = arena.allocate(n * 4);
  const Buffer& by = arena.allocate(n * 4);
  EXPECT_EQ(bx.mapped, nullptr);
  upload(*staged, bx, x.data(), n * 4);
  upload(*staged, by, y.data(), n * 4);
  PipelineDesc d;
  d.shader = "vector_axpy";
  d.spec = {64, specFloat(-2.f)};
  d.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  d.push_constant_bytes = 4;
  Recorder rec(*staged);
  uint32_t count = n;
  rec.dispatch(staged->pipeline(d), {{bx, Access::Read}, {by, Access::ReadWrite}}, &count, 4, (n + 63) / 64);
  rec.submitAndWait();
  std::vector<float> out(n);
  download(*staged, by, out.data(), n * 4);
  for (size_t i = 0; i < n; ++i) EXPECT_FLOAT_EQ(out[i], -2.f * x[i] + y[i]) << i;
  std::vector<float> partial(10);
  download(*staged, by, partial.data(), 40, 100 * 4);
  for (size_t i = 0; i < 10; ++i) EXPECT_FLOAT_EQ(partial[i], out[100 + i]);
}

TEST_F(EngineCore, ProfilingReportsPerOpTimes) {
  ContextOptions options;
  options.validation = true;
  options.profiling = true;
  auto profiled = Context::create(options);
  if (!profiled->profiling()) GTEST_SKIP() << "device has no timestamps";
  const size_t n = 4096;
  Arena arena(*profiled, MemoryClass::Activations);
  const Buffer& bx = arena.allocate(n * 4);
  const Buffer& by = arena.allocate(n * 4);
  PipelineDesc d;
  d.shader = "vector_axpy";
  d.spec = {64, specFloat(1.f)};
  d.bindings = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  d.push_constant_bytes = 4;
  Recorder rec(*profiled);
  uint32_t count = n;
  rec.fill(bx, 0);
  rec.fill(by, 0);
  rec.dispatch(profiled->pipeline(d), {{bx, Access::Read}, {by, Access::ReadWrite}}, &count, 4, n / 64, 1, 1, "axpy-1");
  rec.dispatch(profiled->pipeline(d), {{bx, Access::Read}, {by, Access::ReadWrite}}, &count, 4, n / 64, 1, 1, "axpy-2");
  const auto submitted = std::chrono::steady_clock::now();
  rec.submitAndWait();
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - submitted).count();
  ASSERT_EQ(rec.timings().size(), 4u);
  EXPECT_EQ(rec.timings()[2].label, "axpy-1");
  EXPECT_EQ(rec.timings()[3].label, "axpy-2");
  // Every op does work, so each takes time (measured on lavapipe: 0.17 to 10 ms); the device
  // ran them all inside the host's wait, so together they fit in its wall time (a wrong
  // timestamp period or unit would not).
  double sum_ms = 0;
  for (const auto& t : rec.timings()) {
    std::printf("%s: %.4f ms\n", t.label.c_str(), t.milliseconds);
    EXPECT_GT(t.milliseconds, 0.0) << t.label;
    sum_ms += t.milliseconds;
  }
  EXPECT_LE(sum_ms, wall_ms) << "the ops' timings add up to more than the submission's wall time";
}

TEST(EngineLabels, StageLabelSplitsAtTheFirstSlash) {
  const StageLabel single = splitStageLabel("enc0.conv1");
  EXPECT_EQ(single.op, "enc0.conv1");
  EXPECT_EQ(single.stage, "");
  const StageLabel staged = splitStageLabel("dec0.conv2/gemm");
  EXPECT_EQ(staged.op, "dec0.conv2");
  EXPECT_EQ(staged.stage, "gemm");
}
