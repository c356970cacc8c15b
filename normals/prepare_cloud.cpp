#include "normals/prepare_cloud.h"

#include <algorithm>

#include "normals/estimate_noise.h"

namespace nvd::normals {

namespace {

void estimateInto(PreparedCloud& out, const NormalOptions& options) {
  PointCloud bare;
  bare.points = out.cloud.points;
  CloudNormals estimated = estimateNormals(bare, options);
  out.cloud.normals = std::move(estimated.normals);
  out.normal_estimate = estimated.estimate;
  out.normals = "estimated";
}

}  // namespace

PreparedCloud prepareCloud(PointCloud cloud, const PrepareOptions& o) {
  PreparedCloud out;
  out.cloud = std::move(cloud);
  // The noise of the points as given: the normals' k, and the denoising's where the normals are given.
  double noise = estimateNoise(out.cloud);
  if (out.cloud.hasNormals()) {
    out.normals = "given";
  } else if (o.estimate_missing) {
    NormalOptions first = o.normals;
    first.noise = noise;
    estimateInto(out, first);
    // Read once more with the estimated normals' signs: a bare neighbourhood straddles the two
    // sides of a wall thinner than itself and reads half the wall as noise (synthetic 110000, a
    // plate 5.6 voxels thick at 0.5 % noise: 3.6 voxels bare, 1.2 with the signs, 1.0 put in).
    // The smaller one: where the signs are wrong they mix the sides again.
    noise = std::min(noise, estimateNoise(out.cloud));
  }
  if (!o.denoise || !out.cloud.hasNormals() || !(o.voxel > 0)) return out;
  DenoisedCloud denoised = denoisePoints(out.cloud, noise, o.voxel, o.denoising);
  out.denoise = denoised.report;
  if (!out.denoise.applied) return out;
  out.cloud = std::move(denoised.cloud);
  // On the denoised points the normals come out sharper at edges; estimated once more there,
  // each takes the sign of the first estimate's: the occupancy that orients them reads a
  // thick noisy shell as closed, but a thin smooth one with random gaps as open (measured:
  // 38 % of mal_vis's signs flipped at 1 % noise, against 0.5 % on the noisy points).
  if (out.normals == "estimated") {
    const std::vector<Vec3f> first = out.cloud.normals;
    const NormalEstimate first_estimate = out.normal_estimate;
    estimateInto(out, o.normals);
    for (size_t i = 0; i < first.size(); ++i)
      if (out.cloud.normals[i].dot(first[i]) < 0) out.cloud.normals[i] = -out.cloud.normals[i];
    out.normal_estimate.oriented_by_outside = first_estimate.oriented_by_outside;
    out.normal_estimate.oriented_by_wall = first_estimate.oriented_by_wall;
    out.normal_estimate.oriented_by_neighbours = first_estimate.oriented_by_neighbours;
    out.normal_estimate.encloses_volume = first_estimate.encloses_volume;
  }
  return out;
}

}  // namespace nvd::normals
