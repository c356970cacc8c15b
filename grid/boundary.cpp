#include "grid/boundary.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/grid_npy.h"
#include "io/npy.h"

namespace nvd::grid {

BoundaryOptions boundaryOptionsFromFlag(const std::string& flag) {
  BoundaryOptions o;
  if (flag == "analytic") {
    o.source = BoundarySource::Analytic;
  } else if (flag == "nvd") {
    o.source = BoundarySource::Network;
  } else {
    o.source = BoundarySource::File;
    o.path = flag;
  }
  return o;
}

BoundaryMask computeBoundary(gpu::Context& context, const UdfGrid& udf, const BoundaryOptions& o) {
  switch (o.source) {
    case BoundarySource::Analytic: return analyticBoundary(udf, o.band, o.max_turn_degrees);
    case BoundarySource::File: return boundaryFromNpy(o.path, udf.resolution);
    case BoundarySource::Network: return networkBoundary(context, udf, o);
  }
  throw Error("boundary: unknown source");
}

BoundaryMask analyticBoundary(const UdfGrid& udf, float band, float max_turn_degrees) {
  if (udf.channels != 4) throw Error("analytic boundary: the UDF grid needs 4 channels (d, gx, gy, gz)");
  const int R = udf.resolution;
  const double max_rate = max_turn_degrees * 3.14159265358979323846 / 180.0;
  BoundaryMask mask(R, 1, 0);
  tbb::parallel_for(0, R, [&](int i) {
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        if (!(udf.at(i, j, k, 0) <= band)) continue;
        const Vec3d g(udf.at(i, j, k, 1), udf.at(i, j, k, 2), udf.at(i, j, k, 3));
        bool turns = false;
        for (int dx = -1; dx <= 1 && !turns; ++dx)
          for (int dy = -1; dy <= 1 && !turns; ++dy)
            for (int dz = -1; dz <= 1 && !turns; ++dz) {
              const int x = i + dx, y = j + dy, z = k + dz;
              if ((dx | dy | dz) == 0 || x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
              if (!(udf.at(x, y, z, 0) <= band)) continue;
              const Vec3d h(udf.at(x, y, z, 1), udf.at(x, y, z, 2), udf.at(x, y, z, 3));
              // |g.h|: g flips sign across the surface itself, which is no discontinuity.
              const double angle = std::acos(std::clamp(std::abs(g.dot(h)), 0.0, 1.0));
              turns = angle > max_rate * std::sqrt(double(dx * dx + dy * dy + dz * dz));
            }
        mask.at(i, j, k) = turns ? 1 : 0;
      }
  });
  return mask;
}

BoundaryMask boundaryFromNpy(const std::string& path, int resolution) {
  const io::NpyArray a = io::readNpy(path);
  if (a.shape.size() != 3 || a.shape[0] != a.shape[1] || a.shape[1] != a.shape[2])
    throw Error(path + ": a boundary grid must have shape (R,R,R)");
  if (int(a.shape[0]) != resolution)
    throw Error(path + ": boundary grid resolution " + std::to_string(a.shape[0]) + " does not match the UDF resolution " +
                std::to_string(resolution));
  BoundaryMask mask(resolution, 1, 0);
  if (a.dtype == "|u1") {
    const auto v = a.asUint8();
    for (size_t n = 0; n < v.size(); ++n) mask.data[n] = v[n] != 0;
    return mask;
  }
  if (a.dtype != "<i4") throw Error(path + ": a boundary grid must be uint8 (mask) or int32 (labels), not " + a.dtype);
  const auto labels = a.asInt32();
  const int R = resolution;
  tbb::parallel_for(0, R, [&](int i) {
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        const int32_t l = labels[mask.node(i, j, k)];
        const int nb[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const auto& o : nb) {
          const int x = i + o[0], y = j + o[1], z = k + o[2];
          if (x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
          if (labels[mask.node(x, y, z)] != l) {
            mask.at(i, j, k) = 1;
            break;
          }
        }
      }
  });
  return mask;
}

}  // namespace nvd::grid
