#include "fit/model_solid.h"

#include "fit/solid_occupancy.h"

namespace nvd::fit {

SolidResult buildModelSolid(const Reconstruction& r, const UdfGrid& udf, const PointCloud& points) {
  const Grid3<int8_t> occupancy = solidOccupancy(udf);
  const PointCloud oriented = orientedSurfacePoints(udf, occupancy, points);
  std::vector<Surface> surfaces;
  surfaces.reserve(r.surfaces.size());
  for (const auto& s : r.surfaces) surfaces.push_back(s.surface);
  return buildSolid(surfaces, occupancy, oriented);
}

}  // namespace nvd::fit
