#pragma once
// Connected components of the set voxels of a grid, 26-connectivity. Labels are 0..K-1,
// numbered by each component's smallest voxel index (C order), -1 for unset voxels, so the
// GPU pass and the CPU reference give identical grids.
//
// GPU: per-voxel lock-free union-find (init, merge with the 13 preceding neighbours,
// compress), then the roots are numbered by a chunked prefix sum; 6 dispatches in one
// submission. The labels are r32ui texel buffers, so grids are limited by
// maxTexelBufferElements (voxels) and, for the byte mask, maxStorageBufferRange (bytes):
// R <= 512 on lavapipe.
#include "core/grid.h"

namespace nvd::gpu {
class Context;
}

namespace nvd::grid {

struct Components {
  LabelGrid labels;
  int count = 0;
};

Components labelComponents(gpu::Context& context, const Grid3<uint8_t>& voxels);
Components labelComponentsReference(const Grid3<uint8_t>& voxels);

}  // namespace nvd::grid
