#include "fit/model/reconstruction.h"

namespace nvd::fit {

std::vector<int32_t> ownerGrid(const Reconstruction& r, size_t nodes) {
  std::vector<int32_t> owner(nodes, -1);
  for (size_t s = 0; s < r.surfaces.size(); ++s)
    for (size_t v : r.surfaces[s].nodes) owner[v] = int32_t(s);
  return owner;
}

const char* curveSourceName(CurveSource source) {
  static const char* names[] = {"intersection", "common_boundary", "cell"};
  return names[int(source)];
}

}  // namespace nvd::fit
