#include "cad/voronoi_labels.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include "cad/nearest_primitive_mesh.h"
#include "core/error.h"

namespace nvd::cad {

BoundaryMask boundaryOfLabels(const LabelGrid& nearest) {
  const int r = nearest.resolution;
  BoundaryMask boundary(r, 1, 0);
  tbb::parallel_for(0, r, [&](int i) {
    for (int j = 0; j < r; ++j)
      for (int k = 0; k < r; ++k) {
        const int32_t id = nearest.at(i, j, k);
        uint8_t flag = 0;
        for (int di = -1; di <= 1 && !flag; ++di) {
          const int ii = i + di;
          if (ii < 0 || ii >= r) continue;
          for (int dj = -1; dj <= 1 && !flag; ++dj) {
            const int jj = j + dj;
            if (jj < 0 || jj >= r) continue;
            for (int dk = -1; dk <= 1; ++dk) {
              const int kk = k + dk;
              if (kk < 0 || kk >= r) continue;
              if (nearest.at(ii, jj, kk) != id) {
                flag = 1;
                break;
              }
            }
          }
        }
        boundary.at(i, j, k) = flag;
      }
  });
  return boundary;
}

VoronoiLabels computeVoronoiLabels(const GroundTruth& gt, int resolution) {
  if (resolution < 2 || resolution > 1024) throw Error("--resolution must be in [2, 1024]");
  const MeshNearestPrimitive query(gt);
  if (query.mesh().triangles.empty()) throw Error("shape has no triangulated faces to label the grid with");
  VoronoiLabels labels;
  labels.nearest = LabelGrid(resolution, 1, -1);
  labels.distance = UdfGrid(resolution, 1, 0.0f);
  tbb::parallel_for(tbb::blocked_range2d<int>(0, resolution, 0, resolution), [&](const tbb::blocked_range2d<int>& range) {
    for (int i = range.rows().begin(); i < range.rows().end(); ++i)
      for (int j = range.cols().begin(); j < range.cols().end(); ++j) {
        int hint = -1;
        for (int k = 0; k < resolution; ++k) {
          const MeshNearestPrimitive::Result r = query.query(labels.nearest.position(i, j, k), hint);
          hint = r.triangle;
          labels.nearest.at(i, j, k) = r.primitive;
          labels.distance.at(i, j, k) = float(r.distance);
        }
      }
  });
  labels.boundary = boundaryOfLabels(labels.nearest);
  return labels;
}

}  // namespace nvd::cad
