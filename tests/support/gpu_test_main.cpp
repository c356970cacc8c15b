#include <cstdint>
#include <cstdlib>
#include <memory>

#include "tests/support/gpu_test.h"

namespace nvd::testing {

gpu::Context& GpuTest::context() {
  static std::unique_ptr<gpu::Context> ctx = [] {
    gpu::ContextOptions options;
    options.validation = true;
    return gpu::Context::create(options);
  }();
  return *ctx;
}

int GpuTest::resolutionPastStorageRange() {
  const auto& info = context().info();
  int R = 2;
  while (uint64_t(R) * R * R * 4 <= info.max_storage_buffer_range && R <= 400) ++R;
  const uint64_t voxels = uint64_t(R) * R * R;
  return R <= 400 && voxels <= info.max_texel_buffer_elements && voxels <= info.max_storage_buffer_range ? R : 0;
}

void GpuTest::SetUp() {
  context();
  gpu::resetValidationErrorCount();
}

void GpuTest::TearDown() {
  EXPECT_EQ(gpu::validationErrorCount(), 0u) << "the Vulkan validation layer reported errors (see stderr)";
}

}  // namespace nvd::testing

int main(int argc, char** argv) {
  setenv("NVD_VALIDATION", "1", 0);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
