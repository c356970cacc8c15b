#include "fit/brep/model_solid.h"

#include <algorithm>
#include <chrono>

#include "fit/primitives/fit_tolerances.h"
#include "fit/brep/solid_occupancy.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

namespace {
// Each surface is bounded in the arrangement by at most this many of its support nodes' feet.
constexpr size_t kMaxSupportFeet = 4000;
}  // namespace

SolidResult buildModelSolid(const Reconstruction& r, const UdfGrid& udf, const PointCloud& points) {
  const auto t0 = std::chrono::steady_clock::now();
  const Grid3<int8_t> occupancy = solidOccupancy(udf, points);
  const PointCloud oriented = orientedSurfacePoints(udf, occupancy, points);
  std::vector<Surface> surfaces;
  std::vector<std::vector<Vec3d>> supports;
  surfaces.reserve(r.surfaces.size());
  for (const auto& s : r.surfaces) {
    surfaces.push_back(s.surface);
    // A few thousand of the supporting nodes' feet bound the surface's range well enough.
    supports.push_back(supportFeet(s, udf, kMaxSupportFeet));
  }
  // The bar the residue uses for points no surface explains (FitTolerances::unexplained).
  FitTolerances tol;
  tol.voxel = gridSpacing(udf.resolution);
  tol.noise = r.noise;
  SolidOptions options;
  options.points_within = tol.unexplained();
  // The grid's inside and outside, the oriented points and the supports are the solid's first stage.
  const double prepared = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SolidResult solid = buildSolid(surfaces, occupancy, oriented, options, supports, points.points);
  solid.stage_seconds.insert(solid.stage_seconds.begin(), {"occupancy", prepared});
  solid.seconds += prepared;
  return solid;
}

Reconstruction withSolidSurfaces(Reconstruction model, const SolidResult& solid) {
  if (solid.snapped_surfaces.size() != model.surfaces.size()) return model;
  for (size_t s = 0; s < model.surfaces.size(); ++s) model.surfaces[s].surface = solid.snapped_surfaces[s];
  return model;
}

}  // namespace nvd::fit
