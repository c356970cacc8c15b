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
