#include "fit/merge_coincident.h"

#include <algorithm>
#include <numeric>

#include "fit/fit_cell.h"
#include "fit/solid_snap.h"

namespace nvd::fit {

namespace {

// A cheap prefilter before any distance is measured: same type, axes within this angle and
// offsets within this many surface tolerances (sameSurface of fit/solid_snap.h).
constexpr double kPrefilterDegrees = 5.0;
constexpr double kPrefilterTolerances = 3.0;

}  // namespace

int mergeCoincidentSurfaces(std::vector<SurfaceInstance>& instances, const SupportPoints& support,
                            const FitTolerances& tol) {
  std::vector<size_t> by_size(instances.size());
  std::iota(by_size.begin(), by_size.end(), size_t(0));
  std::stable_sort(by_size.begin(), by_size.end(),
                   [&](size_t a, size_t b) { return instances[a].seeds.size() > instances[b].seeds.size(); });
  int merged = 0;
  // Smallest first: each looks for the largest live surface that explains it.
  for (auto small = by_size.rbegin(); small != by_size.rend(); ++small) {
    SurfaceInstance& part = instances[*small];
    if (!part.alive || part.seeds.empty()) continue;
    bool input = false;
    const FitPoints own = support.preferred(part.seeds, &input);
    if (own.points.empty()) continue;
    const double e_own = meanSurfaceDistance(part.surface, own.points);
    const double allowance = input ? tol.slack() : tol.projectedSlack();
    for (size_t large : by_size) {
      if (large == *small) break;  // only larger ones absorb
      SurfaceInstance& whole = instances[large];
      if (!whole.alive ||
          !sameSurface(whole.surface, part.surface, kPrefilterTolerances * tol.surface(), kPrefilterDegrees * M_PI / 180))
        continue;
      const double e = meanSurfaceDistance(whole.surface, own.points);
      if (e > tol.surface() || e > 1.5 * e_own + allowance) continue;
      whole.seeds.insert(whole.seeds.end(), part.seeds.begin(), part.seeds.end());
      whole.cells.insert(whole.cells.end(), part.cells.begin(), part.cells.end());
      whole.residue = whole.residue && part.residue;
      part.alive = false;
      part.seeds.clear();
      ++merged;
      break;
    }
  }
  return merged;
}

}  // namespace nvd::fit
