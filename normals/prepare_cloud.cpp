#include "normals/prepare_cloud.h"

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
  // The noise of the points as given, estimated once for the normals' k and the denoising.
  const double noise = estimateNoise(out.cloud);
  if (out.cloud.hasNormals()) {
    out.normals = "given";
  } else if (o.estimate_missing) {
    NormalOptions first = o.normals;
    first.noise = noise;
    estimateInto(out, first);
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
