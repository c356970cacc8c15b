#include "fit/cells/ransac_surfaces.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <random>

#include "core/kd_tree.h"

namespace nvd::fit {

namespace {

// A candidate is fitted to the free points within one of these radii (in point spacings,
// taken in turn) of its seed: small ones find narrow faces, large ones keep a curved face's
// shape measurable; fewer than kMinCandidatePoints are no candidate, and more than
// kMaxCandidatePoints are thinned evenly, which keeps the fit cheap.
constexpr double kCandidateRadii[] = {3.0, 6.0, 12.0};
constexpr size_t kMinCandidatePoints = 12;
constexpr size_t kMaxCandidatePoints = 300;

FitPoints gather(const FitPoints& p, const std::vector<int>& idx) {
  FitPoints s;
  s.points.reserve(idx.size());
  for (int i : idx) {
    s.points.push_back(p.points[i]);
    if (p.hasNormals()) s.normals.push_back(p.normals[i]);
  }
  return s;
}

// Each point's neighbours within one inlier step, found once: every candidate of every round
// floods over the same steps, and the searches were most of the RANSAC's time.
struct StepGraph {
  std::vector<size_t> first;  // point i's neighbours are next[first[i] .. first[i + 1])
  std::vector<int> next;
};

StepGraph stepGraph(const std::vector<Vec3f>& points, const KdTree& tree, double step) {
  std::vector<std::vector<int>> near(points.size());
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    tree.forEachWithin(points[i], float(step), [&](int j) {
      if (size_t(j) != i) near[i].push_back(j);
    });
  });
  StepGraph g;
  g.first.assign(points.size() + 1, 0);
  for (size_t i = 0; i < points.size(); ++i) g.first[i + 1] = g.first[i] + near[i].size();
  g.next.reserve(g.first.back());
  for (const auto& n : near) g.next.insert(g.next.end(), n.begin(), n.end());
  return g;
}

// Inliers of `surface` among the free points that are reachable from `seed` through inlier
// steps (a surface's far-away coincidental inliers are not its own).
std::vector<int> connectedInliers(const FitPoints& p, const StepGraph& steps, const std::vector<char>& free_point,
                                  const Surface& surface, double inlier, int seed) {
  std::vector<char> seen(p.size(), 0);
  std::vector<int> members, stack{seed};
  seen[seed] = 1;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    members.push_back(i);
    for (size_t e = steps.first[i]; e < steps.first[i + 1]; ++e) {
      const int j = steps.next[e];
      if (seen[j] || !free_point[j]) continue;
      seen[j] = 1;
      if (surfaceDistance(surface, p.points[j]) < inlier) stack.push_back(j);
    }
  }
  std::sort(members.begin(), members.end());
  return members;
}

// The round's pick (RansacOptions::simpler_share); candidates.size() when none has a member.
size_t chosenCandidate(const FitPoints& points, const std::vector<std::pair<Surface, std::vector<int>>>& candidates,
                       double simpler_share) {
  size_t most = candidates.size();
  for (size_t i = 0; i < candidates.size(); ++i)
    if (!candidates[i].second.empty() && (most == candidates.size() || candidates[i].second.size() > candidates[most].second.size()))
      most = i;
  if (most == candidates.size() || simpler_share <= 0) return most;
  const double bar = simpler_share * double(candidates[most].second.size());
  const auto error = [&](size_t i) {
    return meanSurfaceDistance(candidates[i].first, gather(points, candidates[i].second).points);
  };
  const double most_error = error(most);
  size_t pick = most;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const auto& [surface, members] = candidates[i];
    if (double(members.size()) < bar || surfaceSimplicity(surface.type) >= surfaceSimplicity(candidates[most].first.type) ||
        error(i) > most_error)
      continue;
    const int rank = surfaceSimplicity(surface.type), pick_rank = surfaceSimplicity(candidates[pick].first.type);
    if (rank < pick_rank || (rank == pick_rank && members.size() > candidates[pick].second.size())) pick = i;
  }
  return pick;
}

}  // namespace

std::vector<CellSurface> ransacSurfaces(const FitPoints& points, const FitTolerances& tol, uint64_t seed,
                                        const RansacOptions& o) {
  std::vector<CellSurface> out;
  if (points.size() < o.min_inliers) return out;
  std::vector<Vec3f> pf;
  pf.reserve(points.size());
  for (const auto& p : points.points) pf.push_back(p.cast<float>());
  const KdTree tree(pf);
  std::vector<char> free_point(points.size(), 1);
  size_t free_count = points.size();
  std::mt19937_64 rng(seed);
  const double unit = o.spacing > 0 ? o.spacing : tol.voxel;
  const double inlier = tol.ransacInlier();
  const StepGraph steps = stepGraph(pf, tree, 2.0 * unit);
  const int most_flexible = surfaceSimplicity(o.most_flexible);
  while (int(out.size()) < o.max_surfaces && free_count >= o.min_inliers) {
    std::vector<int> free_idx;
    for (size_t i = 0; i < points.size(); ++i)
      if (free_point[i]) free_idx.push_back(int(i));
    std::uniform_int_distribution<size_t> pick(0, free_idx.size() - 1);
    // The round's seeds are drawn in order, its candidates fitted in parallel, and the best is
    // the one with most members, the earliest on a tie: what one loop over them would keep, so
    // the result does not depend on the thread count.
    std::vector<int> seeds(size_t(std::max(0, o.iterations)));
    for (int& s : seeds) s = free_idx[pick(rng)];
    std::vector<std::pair<Surface, std::vector<int>>> candidates(seeds.size());
    tbb::parallel_for(size_t(0), seeds.size(), [&](size_t it) {
      const int s = seeds[it];
      std::vector<int> nb;
      tree.forEachWithin(pf[s], float(kCandidateRadii[it % 3] * unit), [&](int j) {
        if (free_point[j]) nb.push_back(j);
      });
      if (nb.size() < kMinCandidatePoints) return;
      std::sort(nb.begin(), nb.end());
      if (nb.size() > kMaxCandidatePoints) {
        std::vector<int> thin;
        for (size_t k = 0; k < kMaxCandidatePoints; ++k) thin.push_back(nb[k * nb.size() / kMaxCandidatePoints]);
        nb.swap(thin);
      }
      const auto fit = bestSurface(gather(points, nb), tol.projectedSlack(), most_flexible);
      if (!fit || fit->error > tol.surface()) return;
      candidates[it] = {fit->surface, connectedInliers(points, steps, free_point, fit->surface, inlier, s)};
    });
    const size_t best = chosenCandidate(points, candidates, o.simpler_share);
    if (best >= candidates.size() || candidates[best].second.size() < o.min_inliers) break;
    Surface best_surface = candidates[best].first;
    std::vector<int> best_members = std::move(candidates[best].second);
    // Refit on the members, then take the members of the refit surface.
    if (auto refit = bestSurface(gather(points, best_members), tol.projectedSlack(), most_flexible); refit && refit->error <= tol.surface()) {
      auto members = connectedInliers(points, steps, free_point, refit->surface, inlier, best_members[0]);
      if (members.size() >= best_members.size()) {
        best_members = std::move(members);
        best_surface = refit->surface;
      }
    }
    CellSurface cs;
    cs.surface = best_surface;
    cs.members = best_members;
    cs.error = meanSurfaceDistance(best_surface, gather(points, best_members).points);
    for (int i : best_members) {
      free_point[i] = 0;
      --free_count;
    }
    out.push_back(std::move(cs));
  }
  return out;
}

}  // namespace nvd::fit
