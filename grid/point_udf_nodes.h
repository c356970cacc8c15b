#pragma once
// The CPU point UDF of grid/udf.h (tangent-disk distance blended into the nearest-point
// distance between band and blend_end) at chosen nodes of the R^3 grid: the kd-tree and the
// tangent disks (computePointDisksReference) are built once, then any box of nodes is
// evaluated exactly, node by node, with no far-field shortcut. computePointUdfReference is
// this over the whole grid, so there is one definition of the CPU values; a 34^3 training
// patch costs ~40k node queries instead of the R^3 of a whole grid.
#include <vector>

#include "core/grid.h"
#include "core/kd_tree.h"
#include "core/node_box.h"
#include "grid/udf.h"

namespace nvd::grid {

class PointUdfNodes {
 public:
  // Throws nvd::Error for an empty cloud or a resolution outside 2..1024.
  PointUdfNodes(const PointCloud& canonical, int resolution, const UdfOptions& options = {});

  // d, gx, gy, gz at global node (i, j, k); any integers (the definition extends past the grid).
  void evaluate(int i, int j, int k, float out[4]) const;
  // The box's nodes as a Grid3 of resolution box.edge, 4 channels. Nodes outside the R^3 grid
  // get d = +inf and g = 0: no band voxel, so a local rule over the box (analyticBoundary)
  // skips them exactly as the whole grid skips out-of-range neighbours.
  UdfGrid box(const NodeBox& box) const;

  int resolution() const { return resolution_; }

 private:
  std::vector<Vec3f> points_;
  KdTree tree_;
  std::vector<PointDisk> disks_;
  float max_radius_ = 0.f;
  float spacing_ = 0.f;
  int resolution_ = 0;
  UdfOptions options_;
};

}  // namespace nvd::grid
