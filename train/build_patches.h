#pragma once
// The training patches of one synthetic part (what `nvd dataset` writes per seed):
//   1. synth::generatePart(seed) -> cad::extractGroundTruth: the part in its canonical frame
//      (core/frame.h), the frame `nvd gt` writes points.ply and labels.npy in and that
//      `nvd reconstruct DIR/points.ply` takes from gt.json (identity) - so the grid here is
//      the grid inference builds from that scan;
//   2. a simulated scan: cad::poissonDiskPoints, Gaussian noise of sigma noiseSigmaOfSeed
//      (fraction of the diagonal 1.6), normals dropped: the network sees the UDF of a bare
//      cloud (PCA tangent disks, UdfOptions::use_input_normals = false);
//   3. patch origins in [0, R-32]^3 around random input points (choosePatchOrigins), kept
//      when the central 16^3 ([8,24) per axis) holds a band voxel (d <= band), the rule by
//      which inference runs a patch (net/inference.h);
//   4. features d, gx, gy, gz on the 34^3 box of each patch plus a 1-node margin
//      (grid/point_udf_nodes.h, exact CPU values, no far-field shortcut);
//   5. ground-truth boundary flags of the same box (cad::VoronoiLabeller): exact inside the
//      patch, whose 26 neighbours all lie in the box;
//   6. the analytic rule (grid::analyticBoundary) run on the 34^3 box, whose off-grid nodes
//      are no band voxels: exact inside the patch for the same reason.
// Everything is deterministic per seed (synth/random.h streams; the parallel loops only fill
// independent nodes).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "train/patch_file.h"

namespace nvd::cad {
struct GroundTruth;
}

namespace nvd::train {

struct PatchBuildOptions {
  int resolution = 256;
  int patches_per_part = 8;
  size_t points = 10000;
  double max_noise = 0.015;   // noisy parts: sigma uniform in (0, max_noise] of the diagonal
  double clean_share = 0.25;  // this share of parts gets no noise
  double noise = -1.0;        // >= 0: every part gets exactly this sigma (evaluation sets)
  float band = 0.07f;         // the inference band (grid/boundary.h)
};

// Seconds per stage of one part.
struct PartStageSeconds {
  double generate = 0, ground_truth = 0, points = 0, features = 0, labels = 0, analytic = 0;
  double total() const { return generate + ground_truth + points + features + labels + analytic; }
};

struct PartPatches {
  PatchFile file;
  PartStageSeconds seconds;
  std::string family;
  int origin_draws = 0;  // origins drawn, duplicates and centres without band voxels included
  PointCloud cloud;      // the scan of step 2, from which steps 4 and 6 follow (nvd-pack stores it)
};

// Throws nvd::Error naming the option: resolution outside 32..1024, patches < 1, points < 1,
// max_noise outside [0, 0.1], clean_share outside [0, 1].
void checkPatchBuildOptions(const PatchBuildOptions& options);

// The part's noise sigma (fraction of the diagonal): 0 with probability clean_share, else
// uniform in (0, max_noise]; a function of the seed alone.
double noiseSigmaOfSeed(uint64_t seed, double max_noise, double clean_share);

// The scan of step 2, in the canonical frame, without normals.
PointCloud sampleScan(const cad::GroundTruth& gt, uint64_t seed, size_t count, double noise_sigma);

// Candidate origin number `draw` of a part: a random cloud point's nearest node, minus 16,
// plus a jitter uniform in [-7, 8] per axis (so the point's node lands in the centre [8,24)
// before clamping), clamped to [0, R-32]. A function of (seed, draw) alone.
std::array<int, 3> patchOriginCandidate(const PointCloud& cloud, int resolution, uint64_t seed, int draw);

// Steps 1-6 for a generated part. Throws nvd::Error when the seed yields no acceptable part
// ("synthetic part seed ...") or a later stage fails.
PartPatches buildPartPatches(uint64_t seed, const PatchBuildOptions& options);
// Steps 2-6 for a ground truth already extracted (tests; `seed` drives noise, points and
// origins). Fewer than patches_per_part patches only when no more distinct origins with band
// voxels turn up in 64 draws per patch (a tiny grid).
PartPatches buildPatchesOfGroundTruth(const cad::GroundTruth& gt, uint64_t seed, const PatchBuildOptions& options);

}  // namespace nvd::train
