#include "cad/voronoi_labels.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>

#include "cad/nearest_primitive_mesh.h"
#include "cad/triangulate_shape.h"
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
  // The coarse mesh is built from a temporary coarse triangulation; the shape gets its fine
  // one back before the fine mesh is built, so callers see the shape as it was.
  triangulateShape(gt.shape, kFarFieldDeflection, kFarFieldAngle);
  const MeshNearestPrimitive coarse(gt, buildFeatureMesh(gt));
  triangulateShape(gt.shape, kTriangulationDeflection, kTriangulationAngle);
  const MeshNearestPrimitive fine(gt);
  if (fine.mesh().triangles.empty() || coarse.mesh().triangles.empty())
    throw Error("shape has no triangulated faces to label the grid with");
  const double far_threshold = kExactBand + kFarFieldDeflection;
  std::atomic<size_t> far_nodes{0};
  VoronoiLabels labels;
  labels.nearest = LabelGrid(resolution, 1, -1);
  labels.distance = UdfGrid(resolution, 1, 0.0f);
  tbb::parallel_for(tbb::blocked_range2d<int>(0, resolution, 0, resolution), [&](const tbb::blocked_range2d<int>& range) {
    for (int i = range.rows().begin(); i < range.rows().end(); ++i)
      for (int j = range.cols().begin(); j < range.cols().end(); ++j) {
        int coarse_hint = -1, fine_hint = -1;
        size_t row_far = 0;
        for (int k = 0; k < resolution; ++k) {
          const Vec3d p = labels.nearest.position(i, j, k);
          MeshNearestPrimitive::Result r = coarse.query(p, coarse_hint, kFarFieldSlack);
          coarse_hint = r.triangle;
          if (r.distance > far_threshold * (1.0 + kFarFieldSlack)) {
            ++row_far;
          } else {
            r = fine.query(p, fine_hint);
            fine_hint = r.triangle;
          }
          labels.nearest.at(i, j, k) = r.primitive;
          labels.distance.at(i, j, k) = float(r.distance);
        }
        far_nodes += row_far;
      }
  });
  labels.far_field_nodes = far_nodes.load();
  labels.boundary = boundaryOfLabels(labels.nearest);
  return labels;
}

}  // namespace nvd::cad
