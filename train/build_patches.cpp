// The patches of one part (train/build_patches.h).
#include "train/build_patches.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>

#include "cad/add_gaussian_noise.h"
#include "cad/ground_truth.h"
#include "cad/poisson_points.h"
#include "cad/voronoi_labels.h"
#include "core/error.h"
#include "core/frame.h"
#include "grid/point_udf_nodes.h"
#include "synth/generate_part.h"
#include "synth/random.h"
#include "train/patch_features.h"

namespace nvd::train {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Independent random streams of one part, apart from the generator's own attempt seeds.
enum Stream : uint64_t { kNoiseSigma = 1, kPoints = 2, kNoise = 3, kOrigins = 4 };
uint64_t streamSeed(uint64_t seed, Stream stream) { return synth::deriveSeed(seed ^ 0x6E76647061746368ull, stream); }

}  // namespace

void checkPatchBuildOptions(const PatchBuildOptions& o) {
  if (o.resolution < kPatchEdge || o.resolution > 1024)
    throw Error("--resolution " + std::to_string(o.resolution) + " is outside " + std::to_string(kPatchEdge) +
                "..1024");
  if (o.patches_per_part < 1) throw Error("--patches-per-part must be at least 1");
  if (o.points < 1) throw Error("--points must be at least 1");
  if (!(o.max_noise >= 0.0 && o.max_noise <= 0.1))
    throw Error("--max-noise must be in [0, 0.1] (a fraction of the diagonal)");
  if (!(o.clean_share >= 0.0 && o.clean_share <= 1.0)) throw Error("--clean-share must be in [0, 1]");
  if (!(o.band > 0.f)) throw Error("patch band must be positive");
}

double noiseSigmaOfSeed(uint64_t seed, double max_noise, double clean_share) {
  synth::SeededRandom random(streamSeed(seed, kNoiseSigma));
  const double clean = random.unit(), level = random.unit();
  if (clean < clean_share || max_noise <= 0.0) return 0.0;
  return max_noise * (1.0 - level);  // (0, max_noise]
}

PointCloud sampleScan(const cad::GroundTruth& gt, uint64_t seed, size_t count, double noise_sigma) {
  cad::PoissonPoints poisson = cad::poissonDiskPoints(gt, count, streamSeed(seed, kPoints));
  cad::addGaussianNoise(poisson.samples.points, noise_sigma, CanonicalFrame::kDiagonal, streamSeed(seed, kNoise));
  PointCloud cloud;
  cloud.points.reserve(poisson.samples.size());
  for (const Vec3d& p : poisson.samples.points) cloud.points.push_back(p.cast<float>());
  return cloud;  // no normals: the network's input is the UDF of a bare cloud
}

std::array<int, 3> patchOriginCandidate(const PointCloud& cloud, int resolution, uint64_t seed, int draw) {
  if (cloud.size() == 0) throw Error("patch origins: the point cloud is empty");
  synth::SeededRandom random(synth::deriveSeed(streamSeed(seed, kOrigins), uint64_t(draw)));
  const Vec3f& p = cloud.points[size_t(random.integer(0, int(cloud.size()) - 1))];
  const double spacing = gridSpacing(resolution);
  std::array<int, 3> origin{};
  for (int a = 0; a < 3; ++a) {
    const int node = int(std::lround((double(p[a]) + 1.0) / spacing));
    const int jitter = random.integer(-(kPatchEdge / 4 - 1), kPatchEdge / 4);
    origin[size_t(a)] = std::clamp(node - kPatchEdge / 2 + jitter, 0, resolution - kPatchEdge);
  }
  return origin;
}

PartPatches buildPatchesOfGroundTruth(const cad::GroundTruth& gt, uint64_t seed, const PatchBuildOptions& o) {
  checkPatchBuildOptions(o);
  PartPatches out;
  out.file.resolution = o.resolution;
  out.file.seed = seed;
  out.file.band = o.band;
  // The scan uses the sigma as the file records it (f32), so the file alone reproduces it.
  out.file.noise = float(o.noise >= 0.0 ? o.noise : noiseSigmaOfSeed(seed, o.max_noise, o.clean_share));
  const double sigma = double(out.file.noise);

  auto t0 = Clock::now();
  const PointCloud cloud = sampleScan(gt, seed, o.points, sigma);
  out.seconds.points = since(t0);

  // Features: origins drawn until patches_per_part distinct ones have band voxels in their centre.
  t0 = Clock::now();
  const grid::PointUdfNodes udf(cloud, o.resolution, trainingUdfOptions());
  std::set<std::array<int, 3>> seen;
  std::vector<std::array<int, 3>> origins;
  std::vector<UdfGrid> features;
  const int max_draws = 64 * o.patches_per_part;
  while (int(origins.size()) < o.patches_per_part && out.origin_draws < max_draws) {
    const std::array<int, 3> origin = patchOriginCandidate(cloud, o.resolution, seed, out.origin_draws++);
    if (!seen.insert(origin).second) continue;
    UdfGrid box = udf.box(patchBox(origin));
    if (!patchCentreHasBand(box, o.band)) continue;
    origins.push_back(origin);
    features.push_back(std::move(box));
  }
  if (origins.empty()) throw Error("part seed " + std::to_string(seed) + ": no patch centre reaches the band");
  out.seconds.features = since(t0);

  t0 = Clock::now();
  const cad::VoronoiLabeller labeller(gt);
  std::vector<std::vector<uint8_t>> boundary;
  for (const auto& origin : origins)
    boundary.push_back(innerPatchFlags(labeller.label(o.resolution, patchBox(origin)).boundary));
  out.seconds.labels = since(t0);

  // The analytic rule and the copy of the features (train/patch_features.h), as nvd-unpack does.
  t0 = Clock::now();
  for (size_t n = 0; n < origins.size(); ++n)
    out.file.patches.push_back(assembleTrainingPatch(origins[n], features[n], std::move(boundary[n]), o.band));
  out.seconds.analytic = since(t0);
  out.cloud = cloud;
  return out;
}

PartPatches buildPartPatches(uint64_t seed, const PatchBuildOptions& o) {
  checkPatchBuildOptions(o);
  auto t0 = Clock::now();
  const synth::GeneratedPart part = synth::generatePart(seed);
  const double generate = since(t0);
  t0 = Clock::now();
  const cad::GroundTruth gt = cad::extractGroundTruth(part.shape);
  const double ground_truth = since(t0);
  PartPatches out = buildPatchesOfGroundTruth(gt, seed, o);
  out.seconds.generate = generate;
  out.seconds.ground_truth = ground_truth;
  out.family = part.family;
  return out;
}

}  // namespace nvd::train
