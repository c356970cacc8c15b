#pragma once
// Pipeline grids as .npy files: shape (R,R,R) for one channel, (R,R,R,C) otherwise, in the
// C order [i][j][k][c] of core/grid.h. Readers validate shape, dtype and values and throw
// nvd::Error naming the file.
#include <string>

#include "core/grid.h"

namespace nvd::io {

// float32 (R,R,R) -> 1 channel (distance only) or (R,R,R,4) -> d, gx, gy, gz. R >= 2.
// Rejects NaN/Inf values and negative distances.
UdfGrid readUdfNpy(const std::string& path);
BoundaryMask readBoundaryMaskNpy(const std::string& path);  // uint8 (R,R,R)
LabelGrid readLabelGridNpy(const std::string& path);        // int32 (R,R,R)

void writeGridNpy(const std::string& path, const UdfGrid& grid);
void writeGridNpy(const std::string& path, const BoundaryMask& grid);
void writeGridNpy(const std::string& path, const LabelGrid& grid);

}  // namespace nvd::io
