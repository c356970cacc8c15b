#include "train/toy_patches.h"

#include <array>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/splitmix64.h"

namespace nvd::train {

namespace {

struct Plane {
  std::array<double, 3> normal;
  std::array<double, 3> point;
};

TrainingPatch toyPatch(SplitMix64& rng) {
  constexpr int E = kPatchEdge;
  const double voxel = 2.0 / (kToyResolution - 1);
  std::array<Plane, 3> planes{};
  for (Plane& plane : planes) {
    double norm = 0.0;
    do {
      for (double& c : plane.normal) c = rng.uniform(-1.0, 1.0);
      norm = std::sqrt(plane.normal[0] * plane.normal[0] + plane.normal[1] * plane.normal[1] +
                       plane.normal[2] * plane.normal[2]);
    } while (norm < 0.2 || norm > 1.0);  // uniform directions (rejection from the ball)
    for (double& c : plane.normal) c /= norm;
    for (double& c : plane.point) c = rng.uniform(-8.0, 8.0) * voxel;
  }
  TrainingPatch patch;
  patch.features.assign(size_t(kFeatureChannels) * kPatchVoxelCount, 0.f);
  patch.boundary.assign(kPatchVoxelCount, 0);
  patch.analytic.assign(kPatchVoxelCount, 0);
  std::vector<uint8_t> nearest(kPatchVoxelCount);
  for (int i = 0; i < E; ++i)
    for (int j = 0; j < E; ++j)
      for (int k = 0; k < E; ++k) {
        const int v = (i * E + j) * E + k;
        const std::array<double, 3> p{(i - 15.5) * voxel, (j - 15.5) * voxel, (k - 15.5) * voxel};
        double best = INFINITY, best_signed = 0.0;
        for (size_t n = 0; n < planes.size(); ++n) {
          const Plane& pl = planes[n];
          const double s = pl.normal[0] * (p[0] - pl.point[0]) + pl.normal[1] * (p[1] - pl.point[1]) +
                           pl.normal[2] * (p[2] - pl.point[2]);
          if (std::abs(s) < best) best = std::abs(s), best_signed = s, nearest[size_t(v)] = uint8_t(n);
        }
        // The unit vector from the voxel to its closest point: -sign(s) n.
        const double sign = best_signed > 0 ? -1.0 : 1.0;
        patch.features[size_t(v)] = float(best);
        for (int c = 0; c < 3; ++c)
          patch.features[size_t(1 + c) * kPatchVoxelCount + size_t(v)] =
              float(sign * planes[nearest[size_t(v)]].normal[size_t(c)]);
      }
  auto inside = [](int x) { return x >= 0 && x < E; };
  for (int i = 0; i < E; ++i)
    for (int j = 0; j < E; ++j)
      for (int k = 0; k < E; ++k) {
        const int v = (i * E + j) * E + k;
        bool boundary = false, direction_jump = false;
        for (int di = -1; di <= 1; ++di)
          for (int dj = -1; dj <= 1; ++dj)
            for (int dk = -1; dk <= 1; ++dk) {
              if (!inside(i + di) || !inside(j + dj) || !inside(k + dk)) continue;
              const int w = ((i + di) * E + (j + dj)) * E + (k + dk);
              boundary |= nearest[size_t(w)] != nearest[size_t(v)];
              if (std::abs(di) + std::abs(dj) + std::abs(dk) == 1) {  // a crude analytic rule: g turns > 60°
                double dot = 0.0;
                for (int c = 0; c < 3; ++c)
                  dot += double(patch.features[size_t(1 + c) * kPatchVoxelCount + size_t(v)]) *
                         patch.features[size_t(1 + c) * kPatchVoxelCount + size_t(w)];
                direction_jump |= dot < 0.5;
              }
            }
        patch.boundary[size_t(v)] = boundary;
        patch.analytic[size_t(v)] = direction_jump;
      }
  return patch;
}

}  // namespace

PatchFile toyPatchFile(uint64_t seed, int patch_count) {
  SplitMix64 rng{seed};
  PatchFile file;
  file.resolution = kToyResolution;
  file.seed = seed;
  file.noise = 0.f;
  file.band = kToyBand;
  for (int n = 0; n < patch_count; ++n) {
    TrainingPatch patch = toyPatch(rng);
    patch.origin = {32 * (n % 4), 32 * ((n / 4) % 4), 32 * (n / 16)};
    file.patches.push_back(std::move(patch));
  }
  return file;
}

void writeToyDataset(const std::string& dir, int train_files, int val_files, int patches_per_file, uint64_t seed) {
  namespace fs = std::filesystem;
  if (train_files < 0 || val_files < 0 || patches_per_file < 1)
    throw Error("toy data set: file and patch counts must be positive");
  for (const char* split : {"train", "val"}) {
    std::error_code error;
    fs::create_directories(fs::path(dir) / split, error);
    if (error)
      throw Error("toy data set: cannot create " + (fs::path(dir) / split).string() + " (" + error.message() + ")");
  }
  // Seeds far apart per split, so train and val never share a patch.
  for (int n = 0; n < train_files; ++n)
    writePatchFile((fs::path(dir) / "train" / ("toy_" + std::to_string(n) + ".nvdp")).string(),
                   toyPatchFile(seed * 1000003u + uint64_t(n), patches_per_file));
  for (int n = 0; n < val_files; ++n)
    writePatchFile((fs::path(dir) / "val" / ("toy_" + std::to_string(n) + ".nvdp")).string(),
                   toyPatchFile(~(seed * 1000003u + uint64_t(n)), patches_per_file));
}

}  // namespace nvd::train
