// The patch builder of `nvd dataset` (train/build_patches.h) against the whole-grid stages
// it must reproduce at the patch nodes: the CPU point UDF, the Voronoi boundary labels and
// the analytic rule, all on one generated part at R = 64.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cad/ground_truth.h"
#include "cad/voronoi_labels.h"
#include "core/error.h"
#include "grid/boundary.h"
#include "grid/point_udf_nodes.h"
#include "grid/udf.h"
#include "synth/generate_part.h"
#include "train/build_patches.h"

namespace nvd::train {
namespace {

constexpr int kR = 64;
constexpr uint64_t kSeed = 3;  // a bracket: planes, cylinders, fillets

// One part, its scan, and the whole-grid references, built once for the suite.
class TrainBuildPatches : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const synth::GeneratedPart part = synth::generatePart(kSeed);
    gt_ = new cad::GroundTruth(cad::extractGroundTruth(part.shape));
    cloud_ = new PointCloud(sampleScan(*gt_, kSeed, 3000, 0.005));
    grid::UdfOptions o;
    o.use_input_normals = false;
    udf_ = new UdfGrid(grid::computePointUdfReference(*cloud_, kR, o));
    labels_ = new cad::VoronoiLabels(cad::computeVoronoiLabels(*gt_, kR));
  }
  static void TearDownTestSuite() {
    delete labels_;
    delete udf_;
    delete cloud_;
    delete gt_;
  }
  static PatchBuildOptions smallOptions() {
    PatchBuildOptions o;
    o.resolution = kR;
    o.patches_per_part = 5;
    o.points = 3000;
    return o;
  }
  // Boxes inside the grid and across each border.
  static std::vector<NodeBox> testBoxes() {
    return {NodeBox{{15, 20, 9}, 34}, NodeBox{{-1, -1, -1}, 34}, NodeBox{{kR - 33, kR - 33, kR - 33}, 34},
            NodeBox{{-1, 30, kR - 33}, 34}};
  }

  static cad::GroundTruth* gt_;
  static PointCloud* cloud_;
  static UdfGrid* udf_;
  static cad::VoronoiLabels* labels_;
};

cad::GroundTruth* TrainBuildPatches::gt_ = nullptr;
PointCloud* TrainBuildPatches::cloud_ = nullptr;
UdfGrid* TrainBuildPatches::udf_ = nullptr;
cad::VoronoiLabels* TrainBuildPatches::labels_ = nullptr;

TEST_F(TrainBuildPatches, BoxUdfEqualsWholeGridReference) {
  grid::UdfOptions o;
  o.use_input_normals = false;
  const grid::PointUdfNodes nodes(*cloud_, kR, o);
  for (const NodeBox& box : testBoxes()) {
    const UdfGrid sub = nodes.box(box);
    ASSERT_EQ(sub.resolution, box.edge);
    size_t inside = 0;
    for (int a = 0; a < box.edge; ++a)
      for (int b = 0; b < box.edge; ++b)
        for (int c = 0; c < box.edge; ++c) {
          if (!box.inGrid(a, b, c, kR)) {
            ASSERT_TRUE(std::isinf(sub.at(a, b, c, 0)));
            continue;
          }
          ++inside;
          for (int ch = 0; ch < 4; ++ch)  // the same code: bit for bit
            ASSERT_EQ(sub.at(a, b, c, ch), udf_->at(box.first[0] + a, box.first[1] + b, box.first[2] + c, ch))
                << a << " " << b << " " << c << " channel " << ch;
        }
    EXPECT_GT(inside, 30000u);
  }
}

TEST_F(TrainBuildPatches, BoxLabelsEqualWholeGridLabels) {
  const cad::VoronoiLabeller labeller(*gt_);
  for (const NodeBox& box : testBoxes()) {
    const cad::VoronoiLabels sub = labeller.label(kR, box);
    size_t checked_flags = 0, ones = 0;
    for (int a = 0; a < box.edge; ++a)
      for (int b = 0; b < box.edge; ++b)
        for (int c = 0; c < box.edge; ++c) {
          if (!box.inGrid(a, b, c, kR)) {
            ASSERT_EQ(sub.nearest.at(a, b, c), -1);
            ASSERT_EQ(sub.boundary.at(a, b, c), 0);
            continue;
          }
          const int i = box.first[0] + a, j = box.first[1] + b, k = box.first[2] + c;
          ASSERT_EQ(sub.nearest.at(a, b, c), labels_->nearest.at(i, j, k)) << i << " " << j << " " << k;
          ASSERT_EQ(sub.distance.at(a, b, c), labels_->distance.at(i, j, k));
          const bool interior = a > 0 && b > 0 && c > 0 && a < box.edge - 1 && b < box.edge - 1 && c < box.edge - 1;
          if (!interior) continue;  // the margin's own flags miss neighbours outside the box
          ASSERT_EQ(sub.boundary.at(a, b, c), labels_->boundary.at(i, j, k)) << i << " " << j << " " << k;
          ++checked_flags;
          ones += sub.boundary.at(a, b, c);
        }
    EXPECT_GT(checked_flags, 15000u);
    EXPECT_GT(ones, 0u);
  }
  // The whole-grid call is the labeller over the whole grid, and boundaryOfLabels its rule.
  const BoundaryMask rule = cad::boundaryOfLabels(labels_->nearest);
  EXPECT_EQ(rule.data, labels_->boundary.data);
}

TEST_F(TrainBuildPatches, AnalyticRuleOnBoxEqualsWholeGridInsidePatch) {
  grid::UdfOptions o;
  o.use_input_normals = false;
  const grid::PointUdfNodes nodes(*cloud_, kR, o);
  const BoundaryMask whole = grid::analyticBoundary(*udf_);
  size_t ones = 0;
  for (const NodeBox& box : testBoxes()) {
    const BoundaryMask sub = grid::analyticBoundary(nodes.box(box));
    for (int a = 1; a < box.edge - 1; ++a)
      for (int b = 1; b < box.edge - 1; ++b)
        for (int c = 1; c < box.edge - 1; ++c) {
          if (!box.inGrid(a, b, c, kR)) continue;
          const int i = box.first[0] + a, j = box.first[1] + b, k = box.first[2] + c;
          ASSERT_EQ(sub.at(a, b, c), whole.at(i, j, k)) << i << " " << j << " " << k;
          ones += sub.at(a, b, c);
        }
  }
  EXPECT_GT(ones, 100u);
}

TEST_F(TrainBuildPatches, PatchesAreDeterministicCentredAndMatchTheWholeGrid) {
  const PatchBuildOptions o = smallOptions();
  const PartPatches first = buildPatchesOfGroundTruth(*gt_, kSeed, o);
  const PartPatches again = buildPatchesOfGroundTruth(*gt_, kSeed, o);
  ASSERT_EQ(first.file.patches.size(), size_t(o.patches_per_part));
  ASSERT_EQ(again.file.patches.size(), first.file.patches.size());
  EXPECT_EQ(first.file.resolution, kR);
  EXPECT_EQ(first.file.seed, kSeed);
  EXPECT_FLOAT_EQ(first.file.noise, float(noiseSigmaOfSeed(kSeed, o.max_noise, o.clean_share)));

  // The reference grids of this seed's own scan.
  grid::UdfOptions uo;
  uo.use_input_normals = false;
  const UdfGrid udf = grid::computePointUdfReference(sampleScan(*gt_, kSeed, o.points, first.file.noise), kR, uo);
  const BoundaryMask analytic = grid::analyticBoundary(udf);
  std::set<std::array<int32_t, 3>> origins;
  for (size_t n = 0; n < first.file.patches.size(); ++n) {
    const TrainingPatch& p = first.file.patches[n];
    const TrainingPatch& q = again.file.patches[n];
    EXPECT_EQ(p.origin, q.origin);
    EXPECT_EQ(p.features, q.features);
    EXPECT_EQ(p.boundary, q.boundary);
    EXPECT_EQ(p.analytic, q.analytic);
    EXPECT_TRUE(origins.insert(p.origin).second) << "duplicate origin";
    bool centre_band = false;
    size_t boundary_ones = 0;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(p.origin[size_t(a)], 0);
      EXPECT_LE(p.origin[size_t(a)], kR - kPatchEdge);
    }
    for (int i = 0; i < kPatchEdge; ++i)
      for (int j = 0; j < kPatchEdge; ++j)
        for (int k = 0; k < kPatchEdge; ++k) {
          const size_t v = size_t((i * kPatchEdge + j) * kPatchEdge + k);
          const int x = p.origin[0] + i, y = p.origin[1] + j, z = p.origin[2] + k;
          for (int c = 0; c < kFeatureChannels; ++c)
            ASSERT_EQ(p.features[size_t(c) * kPatchVoxelCount + v], udf.at(x, y, z, c));
          ASSERT_EQ(p.boundary[v], labels_->boundary.at(x, y, z)) << x << " " << y << " " << z;
          ASSERT_EQ(p.analytic[v], analytic.at(x, y, z)) << x << " " << y << " " << z;
          boundary_ones += p.boundary[v];
          const bool centre = i >= 8 && i < 24 && j >= 8 && j < 24 && k >= 8 && k < 24;
          centre_band |= centre && p.features[v] <= o.band;
        }
    EXPECT_TRUE(centre_band) << "patch " << n << " has no band voxel in its centre";
    EXPECT_GT(boundary_ones, 0u);
  }
  // Another seed draws other origins.
  const PartPatches other = buildPatchesOfGroundTruth(*gt_, kSeed + 1, o);
  EXPECT_NE(other.file.patches[0].origin, first.file.patches[0].origin);
}

TEST_F(TrainBuildPatches, NoiseIsTheDrawnSigmaOfTheDiagonal) {
  const size_t n = 4000;
  const PointCloud clean = sampleScan(*gt_, 11, n, 0.0);
  const PointCloud noisy = sampleScan(*gt_, 11, n, 0.01);
  ASSERT_EQ(clean.size(), n);
  ASSERT_EQ(noisy.size(), n);
  EXPECT_FALSE(noisy.hasNormals());
  double sum2 = 0;
  for (size_t i = 0; i < n; ++i) sum2 += (noisy.points[i] - clean.points[i]).cast<double>().squaredNorm();
  const double sigma = std::sqrt(sum2 / double(3 * n));  // per axis
  EXPECT_NEAR(sigma, 0.01 * CanonicalFrame::kDiagonal, 0.0008);
}

TEST(TrainNoiseSigma, CleanShareAndRange) {
  const int n = 20000;
  int clean = 0;
  double sum = 0;
  for (int s = 0; s < n; ++s) {
    const double sigma = noiseSigmaOfSeed(uint64_t(s), 0.015, 0.25);
    ASSERT_EQ(sigma, noiseSigmaOfSeed(uint64_t(s), 0.015, 0.25));
    ASSERT_GE(sigma, 0.0);
    ASSERT_LE(sigma, 0.015);
    if (sigma == 0.0) {
      ++clean;
    } else {
      sum += sigma;
    }
  }
  EXPECT_NEAR(double(clean) / n, 0.25, 0.015);
  EXPECT_NEAR(sum / double(n - clean), 0.0075, 0.0003);  // uniform in (0, 0.015]
  for (int s = 0; s < 200; ++s) {
    EXPECT_GT(noiseSigmaOfSeed(uint64_t(s), 0.015, 0.0), 0.0);
    EXPECT_EQ(noiseSigmaOfSeed(uint64_t(s), 0.015, 1.0), 0.0);
    EXPECT_EQ(noiseSigmaOfSeed(uint64_t(s), 0.0, 0.25), 0.0);
  }
}

TEST(TrainPatchOptions, BadOptionsAreRefused) {
  auto refused = [](auto change) {
    PatchBuildOptions o;
    change(o);
    EXPECT_THROW(checkPatchBuildOptions(o), Error);
  };
  refused([](PatchBuildOptions& o) { o.resolution = 31; });
  refused([](PatchBuildOptions& o) { o.resolution = 2048; });
  refused([](PatchBuildOptions& o) { o.patches_per_part = 0; });
  refused([](PatchBuildOptions& o) { o.points = 0; });
  refused([](PatchBuildOptions& o) { o.max_noise = -0.01; });
  refused([](PatchBuildOptions& o) { o.clean_share = 1.5; });
  EXPECT_NO_THROW(checkPatchBuildOptions(PatchBuildOptions{}));
}

}  // namespace
}  // namespace nvd::train
