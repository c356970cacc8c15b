#include "normals/denoise_points.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/kd_tree.h"
#include "normals/estimate_noise.h"
#include "normals/local_planes.h"
#include "normals/local_quadric.h"

namespace nvd::normals {

namespace {

// The k whose quadric averages the noise down to the target: a fit of 6 coefficients over k
// points predicts with about sigma * sqrt(6 / k).
int neighboursForNoise(double noise, double voxel, const DenoiseOptions& o) {
  const double ratio = noise / (o.residual_target_voxels * voxel);
  return int(std::clamp<double>(std::ceil(6.0 * ratio * ratio), o.min_neighbours, o.max_neighbours));
}

// Where point i goes: onto the quadric of its neighbours on its own face, or nowhere.
Vec3f projected(size_t i, const PointCloud& cloud, const std::vector<int>& neighbours, double noise,
                const DenoiseOptions& o) {
  const Vec3d p = cloud.points[i].cast<double>();
  const Vec3d n = cloud.normals[i].cast<double>().normalized();
  const double min_agreement = std::cos(o.normal_agreement_degrees * M_PI / 180.0);
  const double band = o.height_band_sigmas * noise;
  std::vector<int> members{int(i)};
  for (int j : neighbours) {
    const Vec3d q = cloud.points[j].cast<double>();
    // Signed: the other side of a thin wall faces the other way and is another surface.
    if (cloud.normals[j].cast<double>().normalized().dot(n) >= min_agreement && std::abs((q - p).dot(n)) <= band)
      members.push_back(j);
  }
  if (int(members.size()) < o.min_members) return cloud.points[i];
  const std::optional<HeightQuadric> quadric = fitHeightQuadric(cloud.points, members, p, frameAround(n));
  if (!quadric) return cloud.points[i];
  const double shift = quadric->heightAt(p);  // p sits at height 0 of its own frame
  if (!(std::abs(shift) <= o.max_shift_sigmas * noise)) return cloud.points[i];
  return (p + shift * n).cast<float>();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

DenoisedCloud denoisePoints(const PointCloud& cloud, double noise, double voxel, const DenoiseOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DenoisedCloud out;
  out.cloud = cloud;
  DenoiseReport& r = out.report;
  r.noise_before = r.noise_after = noise;
  if (!cloud.hasNormals() || cloud.size() < size_t(o.min_members) || !(noise > o.min_noise_voxels * voxel)) return out;
  r.applied = true;
  r.neighbours = std::min<int>(neighboursForNoise(noise, voxel, o), int(cloud.size()) - 1);
  std::vector<double> shifts;
  for (int pass = 0; pass < o.passes; ++pass) {
    const PointCloud before = out.cloud;
    const KdTree tree(before.points);
    const std::vector<std::vector<int>> neighbours = nearestNeighbours(tree, before.points, r.neighbours);
    tbb::parallel_for(size_t(0), before.size(), [&](size_t i) {
      out.cloud.points[i] = projected(i, before, neighbours[i], noise, o);
    });
  }
  for (size_t i = 0; i < cloud.size(); ++i) {
    const double shift = (out.cloud.points[i] - cloud.points[i]).norm();
    if (shift > 0) shifts.push_back(shift);
  }
  r.moved = shifts.size();
  r.median_shift = median(shifts);
  // The result looks smoother than it is: its local residual misses the error the projection
  // itself makes, which is shared by neighbours (each average is over nearly the same points).
  r.noise_after = std::max(estimateNoise(out.cloud), noise * std::sqrt(o.projection_error_points / r.neighbours));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace nvd::normals
