#pragma once
// Base fixture of every GPU test: one shared Vulkan context (lavapipe in CI) created with the
// Khronos validation layer and synchronization validation; a test fails if the layer
// reported any error while it ran.
#include <gtest/gtest.h>

#include "engine/context.h"

namespace nvd::testing {

class GpuTest : public ::testing::Test {
 protected:
  static gpu::Context& context();
  void SetUp() override;
  void TearDown() override;
};

}  // namespace nvd::testing
