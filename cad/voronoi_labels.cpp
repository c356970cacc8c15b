#include "cad/voronoi_labels.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <limits>
#include <string>

#include "cad/nearest_primitive_mesh.h"
#include "cad/triangulate_shape.h"
#include "core/error.h"

namespace nvd::cad {

BoundaryMask boundaryOfLabels(const LabelGrid& nearest, int resolution, const NodeBox& box) {
  const int r = nearest.resolution;
  BoundaryMask boundary(r, 1, 0);
  // Local node (a,b,c) counts as a neighbour when it is inside the box and the grid.
  auto counts = [&](int a, int b, int c) {
    return a >= 0 && b >= 0 && c >= 0 && a < r && b < r && c < r && box.inGrid(a, b, c, resolution);
  };
  tbb::parallel_for(0, r, [&](int i) {
    for (int j = 0; j < r; ++j)
      for (int k = 0; k < r; ++k) {
        if (!box.inGrid(i, j, k, resolution)) continue;
        const int32_t id = nearest.at(i, j, k);
        uint8_t flag = 0;
        for (int di = -1; di <= 1 && !flag; ++di)
          for (int dj = -1; dj <= 1 && !flag; ++dj)
            for (int dk = -1; dk <= 1; ++dk) {
              if (!counts(i + di, j + dj, k + dk)) continue;
              if (nearest.at(i + di, j + dj, k + dk) != id) {
                flag = 1;
                break;
              }
            }
        boundary.at(i, j, k) = flag;
      }
  });
  return boundary;
}

BoundaryMask boundaryOfLabels(const LabelGrid& nearest) {
  return boundaryOfLabels(nearest, nearest.resolution, NodeBox::wholeGrid(nearest.resolution));
}

VoronoiLabeller::VoronoiLabeller(const GroundTruth& gt) {
  // The coarse mesh is built from a temporary coarse triangulation; the shape gets its fine
  // one back before the fine mesh is built, so callers see the shape as it was.
  triangulateShape(gt.shape, kFarFieldDeflection, kFarFieldAngle);
  coarse_ = std::make_unique<MeshNearestPrimitive>(gt, buildFeatureMesh(gt));
  triangulateShape(gt.shape, kTriangulationDeflection, kTriangulationAngle);
  fine_ = std::make_unique<MeshNearestPrimitive>(gt);
  if (fine_->mesh().triangles.empty() || coarse_->mesh().triangles.empty())
    throw Error("shape has no triangulated faces to label the grid with");
}

VoronoiLabeller::~VoronoiLabeller() = default;

VoronoiLabels VoronoiLabeller::label(int resolution, const NodeBox& box) const {
  if (resolution < 2 || resolution > 1024) throw Error("--resolution must be in [2, 1024]");
  if (box.edge < 1)
    throw Error("voronoi labels: a node box needs an edge of at least 1, not " + std::to_string(box.edge));
  const double far_threshold = kExactBand + kFarFieldDeflection;
  const int n = box.edge;
  std::atomic<size_t> far_nodes{0};
  VoronoiLabels labels;
  labels.nearest = LabelGrid(n, 1, -1);
  labels.distance = UdfGrid(n, 1, std::numeric_limits<float>::infinity());
  // Rows along k, each seeding its BVH searches with the previous node's closest triangle.
  tbb::parallel_for(tbb::blocked_range2d<int>(0, n, 0, n), [&](const tbb::blocked_range2d<int>& range) {
    for (int i = range.rows().begin(); i < range.rows().end(); ++i)
      for (int j = range.cols().begin(); j < range.cols().end(); ++j) {
        int coarse_hint = -1, fine_hint = -1;
        size_t row_far = 0;
        for (int k = 0; k < n; ++k) {
          if (!box.inGrid(i, j, k, resolution)) continue;
          const Vec3d p(gridNodeCoordinate(box.first[0] + i, resolution),
                        gridNodeCoordinate(box.first[1] + j, resolution),
                        gridNodeCoordinate(box.first[2] + k, resolution));
          MeshNearestPrimitive::Result r = coarse_->query(p, coarse_hint, kFarFieldSlack);
          coarse_hint = r.triangle;
          if (r.distance > far_threshold * (1.0 + kFarFieldSlack)) {
            ++row_far;
          } else {
            r = fine_->query(p, fine_hint);
            fine_hint = r.triangle;
          }
          labels.nearest.at(i, j, k) = r.primitive;
          labels.distance.at(i, j, k) = float(r.distance);
        }
        far_nodes += row_far;
      }
  });
  labels.far_field_nodes = far_nodes.load();
  labels.boundary = boundaryOfLabels(labels.nearest, resolution, box);
  return labels;
}

VoronoiLabels computeVoronoiLabels(const GroundTruth& gt, int resolution) {
  if (resolution < 2 || resolution > 1024) throw Error("--resolution must be in [2, 1024]");
  return VoronoiLabeller(gt).label(resolution, NodeBox::wholeGrid(resolution));
}

}  // namespace nvd::cad
