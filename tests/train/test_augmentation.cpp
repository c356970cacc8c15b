// The augmentation: the 48 cube symmetries move voxels and turn direction vectors alike, and
// the data order (with its augmentation draws) resumes exactly from its serialized state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "train/cube_symmetry.h"
#include "train/epoch_sampler.h"
#include "train/toy_patches.h"

namespace nvd::train {
namespace {

namespace fs = std::filesystem;
using Vec = std::array<double, 3>;

Vec centred(int i, int j, int k) { return {i - 15.5, j - 15.5, k - 15.5}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

TEST(CubeSymmetry, FortyEightDistinctOrthogonalMaps) {
  std::set<std::pair<std::array<int, 3>, std::array<bool, 3>>> seen;
  for (int s = 0; s < CubeSymmetry::kCount; ++s) {
    const CubeSymmetry symmetry = CubeSymmetry::fromIndex(s);
    seen.insert({symmetry.axis, symmetry.flip});
    // The images of the unit axes are orthonormal: the map is a rotation or a reflection.
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        Vec ea{}, eb{};
        ea[size_t(a)] = 1, eb[size_t(b)] = 1;
        EXPECT_EQ(dot(symmetry.apply(ea), symmetry.apply(eb)), a == b ? 1.0 : 0.0);
      }
  }
  EXPECT_EQ(seen.size(), 48u);
  const CubeSymmetry identity = CubeSymmetry::fromIndex(0);
  EXPECT_EQ(identity.axis, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(identity.flip, (std::array<bool, 3>{false, false, false}));
  EXPECT_THROW(CubeSymmetry::fromIndex(48), Error);
}

// A field that knows where its surface is: d and g = normalized offset to the point q. After
// a symmetry S the field must be the same construction around S q, voxel for voxel, and the
// flags must follow their voxels (a half-space test becomes the test against S n).
TEST(CubeSymmetry, TransformedFieldIsTheFieldOfTheTransformedGeometry) {
  const Vec q{3.3, -7.1, 5.7};
  const Vec n{0.2, 0.5, -0.8};
  std::vector<float> features(size_t(kFeatureChannels) * kPatchVoxelCount);
  std::vector<uint8_t> flags(kPatchVoxelCount);
  for (int i = 0; i < kPatchEdge; ++i)
    for (int j = 0; j < kPatchEdge; ++j)
      for (int k = 0; k < kPatchEdge; ++k) {
        const int v = (i * kPatchEdge + j) * kPatchEdge + k;
        const Vec p = centred(i, j, k);
        const Vec offset{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
        const double d = std::sqrt(dot(offset, offset));
        features[size_t(v)] = float(d);
        for (int c = 0; c < 3; ++c)
          features[size_t(1 + c) * kPatchVoxelCount + size_t(v)] = float(offset[size_t(c)] / d);
        flags[size_t(v)] = dot(p, n) > 0.3;
      }
  std::vector<float> out(features.size());
  std::vector<uint8_t> out_flags(flags.size());
  for (int s = 0; s < CubeSymmetry::kCount; ++s) {
    const CubeSymmetry symmetry = CubeSymmetry::fromIndex(s);
    transformPatchFeatures(symmetry, features.data(), out.data());
    transformPatchFlags(symmetry, flags.data(), out_flags.data());
    const Vec sq = symmetry.apply(q), sn = symmetry.apply(n);
    double worst = 0.0;
    int flag_errors = 0;
    for (int i = 0; i < kPatchEdge; ++i)
      for (int j = 0; j < kPatchEdge; ++j)
        for (int k = 0; k < kPatchEdge; ++k) {
          const int v = (i * kPatchEdge + j) * kPatchEdge + k;
          const Vec p = centred(i, j, k);
          const Vec offset{sq[0] - p[0], sq[1] - p[1], sq[2] - p[2]};
          const double d = std::sqrt(dot(offset, offset));
          worst = std::max(worst, std::abs(out[size_t(v)] - d));
          for (int c = 0; c < 3; ++c)
            worst =
                std::max(worst, std::abs(out[size_t(1 + c) * kPatchVoxelCount + size_t(v)] - offset[size_t(c)] / d));
          flag_errors += out_flags[size_t(v)] != uint8_t(dot(p, sn) > 0.3);
        }
    EXPECT_LT(worst, 1e-5) << "symmetry " << s;
    EXPECT_EQ(flag_errors, 0) << "symmetry " << s;
  }
}

class EpochSamplerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nvd_sampler_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    writeToyDataset(dir_.string(), 3, 0, 2, 5);  // 6 patches
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(EpochSamplerTest, EveryEpochVisitsEveryPatchOnce) {
  PatchFolder folder((dir_ / "train").string());
  EpochSampler sampler(7);
  std::set<int> symmetries;
  for (int epoch = 1; epoch <= 3; ++epoch) {
    std::set<std::pair<int, int>> visited;
    for (int n = 0; n < 6; ++n) {
      const Sample s = sampler.next(folder);
      visited.insert({s.patch.file, s.patch.patch});
      symmetries.insert(s.symmetry);
      EXPECT_GE(s.symmetry, 0);
      EXPECT_LT(s.symmetry, 48);
    }
    EXPECT_EQ(visited.size(), 6u);
    EXPECT_EQ(sampler.epoch(), epoch);
  }
  EXPECT_GT(symmetries.size(), 8u);
}

TEST_F(EpochSamplerTest, FilesArrivingJoinTheNextEpoch) {
  PatchFolder folder((dir_ / "train").string());
  EpochSampler sampler(7);
  for (int n = 0; n < 6; ++n) sampler.next(folder);
  writePatchFile((dir_ / "train" / "late.nvdp").string(), toyPatchFile(99, 3));
  std::set<std::pair<int, int>> visited;
  for (int n = 0; n < 9; ++n) {
    const Sample s = sampler.next(folder);
    visited.insert({s.patch.file, s.patch.patch});
  }
  EXPECT_EQ(visited.size(), 9u);
  EXPECT_EQ(sampler.epoch(), 2);
}

TEST_F(EpochSamplerTest, ResumedStateDrawsTheSameSamples) {
  PatchFolder folder((dir_ / "train").string());
  EpochSampler sampler(11);
  for (int n = 0; n < 9; ++n) sampler.next(folder);  // into the second epoch
  // A new process: a fresh folder object that reads the files in its own order.
  PatchFolder other_folder((dir_ / "train").string());
  EpochSampler resumed = EpochSampler::deserialize(sampler.serialize(), "test");
  for (int n = 0; n < 20; ++n) {
    const Sample a = sampler.next(folder), b = resumed.next(other_folder);
    EXPECT_EQ(folder.fileName(a.patch.file), other_folder.fileName(b.patch.file)) << n;
    EXPECT_EQ(a.patch.patch, b.patch.patch) << n;
    EXPECT_EQ(a.symmetry, b.symmetry) << n;
  }
  EXPECT_THROW(EpochSampler::deserialize("garbage", "test"), Error);
}

}  // namespace
}  // namespace nvd::train
