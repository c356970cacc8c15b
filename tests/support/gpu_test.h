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
  // The smallest R whose grid of 32-bit values exceeds maxStorageBufferRange while the grid
  // still binds as texels and byte masks (R = 323 on lavapipe), or 0 where no such R up to
  // 400 exists: the whole-grid stages' test of binding past the storage range.
  static int resolutionPastStorageRange();
  void SetUp() override;
  void TearDown() override;
};

}  // namespace nvd::testing
