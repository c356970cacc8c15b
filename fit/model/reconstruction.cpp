#include "fit/model/reconstruction.h"

#include <algorithm>

namespace nvd::fit {

std::vector<int32_t> ownerGrid(const Reconstruction& r, size_t nodes) {
  std::vector<int32_t> owner(nodes, -1);
  for (size_t s = 0; s < r.surfaces.size(); ++s)
    for (size_t v : r.surfaces[s].nodes) owner[v] = int32_t(s);
  return owner;
}

std::vector<Vec3d> supportFeet(const ReconstructedSurface& s, const UdfGrid& udf, size_t max_points) {
  std::vector<Vec3d> feet;
  const size_t step = std::max<size_t>(1, s.nodes.size() / max_points);
  const size_t R = size_t(udf.resolution);
  for (size_t n = 0; n < s.nodes.size(); n += step) {
    const size_t v = s.nodes[n];
    feet.push_back(closestSurfacePoint(s.surface, udf.position(int(v / (R * R)), int((v / R) % R), int(v % R))));
  }
  return feet;
}

const char* curveSourceName(CurveSource source) {
  static const char* names[] = {"intersection", "common_boundary", "cell"};
  return names[int(source)];
}

}  // namespace nvd::fit
