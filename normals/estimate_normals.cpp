#include "normals/estimate_normals.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/kd_tree.h"
#include "normals/estimate_noise.h"
#include "normals/local_planes.h"

namespace nvd::normals {

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double distanceToPlane(const LocalPlane& plane, const Vec3f& p) {
  return std::abs((p.cast<double>() - plane.centroid).dot(plane.normal));
}

double inlierTolerance(const LocalPlane& plane, const NormalOptions& o) {
  return std::max(o.inlier_rms * plane.rms, o.inlier_radius_share * plane.radius);
}

// The k whose planes' noise is a small share of their radius: a plane over radius r tilts by
// about sigma / r, and r grows as sqrt(k) on a surface. sigma is the cloud's noise
// (normals/estimate_noise.h, a quadric's residual: curvature is not taken for noise).
int neighboursForNoise(const PointCloud& cloud, const std::vector<LocalPlane>& planes, int k, const NormalOptions& o) {
  std::vector<double> radii;
  radii.reserve(planes.size());
  for (const LocalPlane& p : planes) radii.push_back(p.radius);
  const double radius = median(radii);
  if (!(radius > 0)) return k;
  const double share = (o.noise >= 0 ? o.noise : estimateNoise(cloud)) / radius;
  if (!(share > o.noise_share)) return k;
  const double grown = k * (share / o.noise_share) * (share / o.noise_share);
  return int(std::min<double>(o.max_neighbours, std::ceil(grown)));
}

// A plane's residual without the bias of fitting it: the RMS of n points about their own
// least-squares plane underestimates the noise by a factor sqrt((n - 3) / n), more for the
// smaller neighbourhoods, which would otherwise win on flat noisy patches.
double unbiasedResidual(const LocalPlane& plane, int members) {
  return plane.rms * std::sqrt(double(members) / double(std::max(1, members - 3)));
}

// The planes of one neighbourhood size: each point's own and the residuals they compete with.
struct PlaneScale {
  int k = 0;
  std::vector<LocalPlane> planes;
};

// The normal of point i: the flattest candidate plane it lies on, of either scale (the larger
// where they tie, as it averages more noise), refitted over i's own neighbours on that plane.
// The small scale is what a strip narrower than the large neighbourhood (a plate's side, a
// short wall) still fits on its own.
Vec3f oneSidedNormal(size_t i, const std::vector<Vec3f>& points, const std::vector<std::vector<int>>& neighbours,
                     const PlaneScale (&scales)[2], double flat_residual, const NormalOptions& o) {
  const LocalPlane* chosen = &scales[1].planes[i];
  int chosen_k = scales[1].k;
  double chosen_residual = unbiasedResidual(*chosen, chosen_k + 1);
  // A neighbourhood as flat as the cloud's typical one straddles no edge: choosing the least
  // residual among many noisy candidates would pick the one that fits its noise best.
  if (chosen_residual <= flat_residual) return chosen->normal.cast<float>();
  bool own = true;
  const size_t candidates = std::min(neighbours[i].size(), size_t(o.candidates));
  const PlaneScale* larger_first[2] = {&scales[1], &scales[0]};
  const int scale_count = scales[0].k > 0 ? 2 : 1;
  for (int s = 0; s < scale_count; ++s) {
    const PlaneScale& scale = *larger_first[s];
    for (size_t c = 0; c <= candidates; ++c) {
      const LocalPlane& plane = scale.planes[c == 0 ? i : size_t(neighbours[i][c - 1])];
      const double residual = unbiasedResidual(plane, scale.k + 1);
      if (residual < chosen_residual && distanceToPlane(plane, points[i]) <= inlierTolerance(plane, o)) {
        chosen = &plane, chosen_k = scale.k, chosen_residual = residual;
        own = c == 0 && scale.k == scales[1].k;
      }
    }
  }
  if (own) return chosen->normal.cast<float>();
  std::vector<int> members{int(i)};
  const size_t reach = std::min(neighbours[i].size(), size_t(chosen_k));
  for (size_t c = 0; c < reach; ++c)
    if (distanceToPlane(*chosen, points[neighbours[i][c]]) <= inlierTolerance(*chosen, o))
      members.push_back(neighbours[i][c]);
  if (int(members.size()) < o.min_refit_points) return chosen->normal.cast<float>();
  return fitLocalPlane(points, members).normal.cast<float>();
}

}  // namespace

CloudNormals estimateNormals(const PointCloud& cloud, const NormalOptions& o) {
  const std::vector<Vec3f>& points = cloud.points;
  if (points.size() < 4) throw Error("normals: " + std::to_string(points.size()) + " points are too few to estimate normals");
  const int most = int(std::min<size_t>(points.size() - 1, size_t(std::max({o.neighbours, o.candidates, o.max_neighbours}))));
  const KdTree tree(points);
  // A clean cloud needs no more than the candidates; a noisy one's grown k is found below, and
  // only then are the lists lengthened (each list is a prefix of a longer one).
  std::vector<std::vector<int>> neighbours =
      nearestNeighbours(tree, points, std::min(most, std::max(o.neighbours, o.candidates)));

  const auto t0 = std::chrono::steady_clock::now();
  CloudNormals out;
  NormalEstimate& e = out.estimate;
  PlaneScale scales[2];
  int k = std::min(o.neighbours, most);
  scales[1] = {k, localPlanes(points, neighbours, k)};
  const int noisy_k = std::min(neighboursForNoise(cloud, scales[1].planes, k, o), most);
  if (noisy_k > k) {
    if (size_t(noisy_k) > neighbours.front().size()) neighbours = nearestNeighbours(tree, points, noisy_k);
    scales[1] = {k = noisy_k, localPlanes(points, neighbours, noisy_k)};
  }
  // On a noisy cloud a small neighbourhood's plane is mostly noise: one scale only.
  if (noisy_k <= k) {
    const int small_k = std::max(o.min_refit_points, k / 2);
    scales[0] = {small_k, localPlanes(points, neighbours, small_k)};
  }
  e.neighbours = k;
  std::vector<double> residuals;
  residuals.reserve(points.size());
  for (const LocalPlane& p : scales[1].planes) residuals.push_back(unbiasedResidual(p, k + 1));
  const double flat_residual = o.flat_residual_factor * median(residuals);

  std::vector<double> gaps;
  gaps.reserve(points.size());
  const size_t gap_neighbour = std::min<size_t>(o.spacing_neighbour, size_t(most)) - 1;
  for (size_t i = 0; i < points.size(); ++i)
    if (neighbours[i].size() > gap_neighbour) gaps.push_back((points[neighbours[i][gap_neighbour]] - points[i]).norm());
  e.spacing = median(gaps);

  std::vector<Vec3f> unoriented(points.size());
  tbb::parallel_for(size_t(0), points.size(),
                    [&](size_t i) { unoriented[i] = oneSidedNormal(i, points, neighbours, scales, flat_residual, o); });

  // The orientation's graph: the clean neighbourhood, not the grown one, so signs do not jump
  // across thin walls.
  std::vector<std::vector<int>> graph(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    graph[i].assign(neighbours[i].begin(), neighbours[i].begin() + std::min<size_t>(neighbours[i].size(), o.neighbours));
  Orientation oriented = orientNormals(points, unoriented, graph, e.spacing, o.orient);
  out.normals = std::move(oriented.normals);
  e.oriented_by_outside = oriented.by_outside;
  e.oriented_by_wall = oriented.by_wall;
  e.oriented_by_neighbours = oriented.by_neighbours;
  e.encloses_volume = oriented.encloses_volume;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace nvd::normals
