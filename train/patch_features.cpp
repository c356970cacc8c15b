#include "train/patch_features.h"

#include "core/error.h"
#include "grid/boundary.h"

namespace nvd::train {

namespace {

constexpr int kMargin = 1;
constexpr int kBoxEdge = kPatchEdge + 2 * kMargin;
constexpr int kCentreFirst = kPatchEdge / 4, kCentreEnd = 3 * kPatchEdge / 4;  // [8, 24)

template <class T, class Out>
void copyInner(const Grid3<T>& box, int channel, Out* out) {
  for (int i = 0; i < kPatchEdge; ++i)
    for (int j = 0; j < kPatchEdge; ++j)
      for (int k = 0; k < kPatchEdge; ++k)
        out[(i * kPatchEdge + j) * kPatchEdge + k] = Out(box.at(i + kMargin, j + kMargin, k + kMargin, channel));
}

void checkBoxEdge(int edge, const char* what) {
  if (edge != kBoxEdge)
    throw Error(std::string(what) + ": a patch box has edge " + std::to_string(edge) + ", expected " +
                std::to_string(kBoxEdge));
}

}  // namespace

grid::UdfOptions trainingUdfOptions() {
  grid::UdfOptions options;
  options.use_input_normals = false;
  return options;
}

NodeBox patchBox(const std::array<int, 3>& origin) {
  return NodeBox{{origin[0] - kMargin, origin[1] - kMargin, origin[2] - kMargin}, kBoxEdge};
}

bool patchCentreHasBand(const UdfGrid& box, float band) {
  checkBoxEdge(box.resolution, "patch centre");
  for (int i = kCentreFirst; i < kCentreEnd; ++i)
    for (int j = kCentreFirst; j < kCentreEnd; ++j)
      for (int k = kCentreFirst; k < kCentreEnd; ++k)
        if (box.at(i + kMargin, j + kMargin, k + kMargin, 0) <= band) return true;
  return false;
}

std::vector<uint8_t> innerPatchFlags(const BoundaryMask& box) {
  checkBoxEdge(box.resolution, "patch flags");
  std::vector<uint8_t> flags(kPatchVoxelCount);
  copyInner(box, 0, flags.data());
  return flags;
}

TrainingPatch assembleTrainingPatch(const std::array<int, 3>& origin, const UdfGrid& box,
                                    std::vector<uint8_t> boundary, float band) {
  checkBoxEdge(box.resolution, "training patch");
  if (boundary.size() != size_t(kPatchVoxelCount))
    throw Error("training patch: " + std::to_string(boundary.size()) + " boundary flags, expected " +
                std::to_string(kPatchVoxelCount));
  TrainingPatch patch;
  patch.origin = {origin[0], origin[1], origin[2]};
  patch.features.resize(size_t(kFeatureChannels) * kPatchVoxelCount);
  for (int c = 0; c < kFeatureChannels; ++c)
    copyInner(box, c, patch.features.data() + size_t(c) * kPatchVoxelCount);
  patch.boundary = std::move(boundary);
  patch.analytic = innerPatchFlags(grid::analyticBoundary(box, band));
  return patch;
}

}  // namespace nvd::train
