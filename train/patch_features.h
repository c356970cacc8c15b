#pragma once
// The part of a training patch that follows from the bare cloud alone (steps 4 and 6 of
// train/build_patches.h): the features d, gx, gy, gz and the analytic rule's flags of a patch,
// from its 34^3 box (the patch plus a 1-node margin). `nvd dataset` computes them beside the
// ground truth; nvd-unpack computes them again from a pack's clouds (train/patch_pack.h) on a
// machine without OpenCASCADE, so both go through these functions and give the same patches.
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/grid.h"
#include "core/node_box.h"
#include "grid/udf.h"
#include "train/patch_file.h"

namespace nvd::train {

// The UDF the network sees: PCA tangent disks of the bare cloud (no normals), as inference
// computes it for a cloud without normals.
grid::UdfOptions trainingUdfOptions();

// The 34^3 box of the patch at `origin`: its 32^3 nodes and a 1-node margin, so the 26
// neighbours of every patch voxel lie in the box.
NodeBox patchBox(const std::array<int, 3>& origin);

// Whether the central 16^3 ([8,24) per axis) of a patch box holds a band voxel (d <= band),
// the rule by which inference runs a patch (net/inference.h).
bool patchCentreHasBand(const UdfGrid& box, float band);

// The inner 32^3 flags of a 34^3 box mask, voxel v = (i*32+j)*32+k.
std::vector<uint8_t> innerPatchFlags(const BoundaryMask& box);

// The patch at `origin` from its feature box (grid::PointUdfNodes::box(patchBox(origin))) and
// its ground-truth flags (kPatchVoxelCount values): the features copied channel-major and the
// analytic rule run on the box, exact inside the patch. Throws nvd::Error on wrong sizes.
TrainingPatch assembleTrainingPatch(const std::array<int, 3>& origin, const UdfGrid& box,
                                    std::vector<uint8_t> boundary, float band);

}  // namespace nvd::train
