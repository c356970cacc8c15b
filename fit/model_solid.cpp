#include "fit/model_solid.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "fit/fit_tolerances.h"
#include "fit/points_on_faces.h"
#include "fit/solid_occupancy.h"
#include "fit/surface.h"

namespace nvd::fit {

SolidResult buildModelSolid(const Reconstruction& r, const UdfGrid& udf, const PointCloud& points) {
  const Grid3<int8_t> occupancy = solidOccupancy(udf);
  const PointCloud oriented = orientedSurfacePoints(udf, occupancy, points);
  std::vector<Surface> surfaces;
  std::vector<std::vector<Vec3d>> supports;
  surfaces.reserve(r.surfaces.size());
  for (const auto& s : r.surfaces) {
    surfaces.push_back(s.surface);
    // The supporting nodes' feet on the surface; a few thousand bound its range well enough.
    std::vector<Vec3d>& support = supports.emplace_back();
    const size_t step = std::max<size_t>(1, s.nodes.size() / 4000);
    const size_t R = size_t(udf.resolution);
    for (size_t n = 0; n < s.nodes.size(); n += step) {
      const size_t v = s.nodes[n];
      const Vec3d p = udf.position(int(v / (R * R)), int((v / R) % R), int(v % R));
      support.push_back(closestSurfacePoint(s.surface, p));
    }
  }
  // Twice the inlier distance, the bar the residue uses for points no surface explains.
  FitTolerances tol;
  tol.voxel = gridSpacing(udf.resolution);
  tol.noise = r.noise;
  const double within = 2.0 * tol.inlier();
  auto attempt = [&](const SolidOptions& options) {
    SolidResult solid = buildSolid(surfaces, occupancy, oriented, options, supports);
    if (solid.faces > 0 && !points.points.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      solid.points_on_faces = shareOfPointsOnFaces(solid.shape, points.points, within);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      solid.stage_seconds.push_back({"points on faces", seconds});
      solid.seconds += seconds;
    }
    return solid;
  };
  SolidResult solid = attempt({});
  // buildSolid tries whole faces already when the faces bounded to their supports give no
  // valid solid. A valid one can still be wrong: a support that stops short (a face the cells
  // split, an axis snapped a little) can leave a gap the labelling closes wrongly, and then
  // few input points lie on its faces. The whole faces are the slower second try, under
  // buildSolid's own bound on retries.
  if (solid.valid && !solid.whole_faces && solid.points_on_faces < kMinPointsOnFaces &&
      solid.seconds <= SolidOptions{}.max_retry_seconds) {
    SolidOptions whole;
    whole.local_faces = false;
    SolidResult second = attempt(whole);
    const double seconds = solid.seconds + second.seconds;
    if (second.valid && second.points_on_faces > solid.points_on_faces + 0.05) {
      second.status += "; whole faces (" + std::to_string(int(std::floor(100 * solid.points_on_faces))) +
                       " % of the points on the faces bounded to their supports)";
      solid = std::move(second);
    } else {
      solid.status += "; whole faces did no better";
    }
    solid.seconds = seconds;
  }
  if (solid.valid && solid.points_on_faces >= 0 && solid.points_on_faces < kMinPointsOnFaces)
    solid.status += "; only " + std::to_string(int(std::floor(100 * solid.points_on_faces))) +
                    " % of the input points lie on its faces (a surface is missing, or cells were labelled wrongly)";
  return solid;
}

}  // namespace nvd::fit
