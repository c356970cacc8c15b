#pragma once
// The whole cell stage on a UDF grid and a boundary mask: band + border marking, hole filling
// along g (GPU), 26-connected components of the remaining band voxels (GPU), tiny cells
// dropped, the cell graph (grid/cell_graph.h).
#include "core/grid.h"
#include "grid/cell_graph.h"
#include "grid/hole_filling.h"

namespace nvd::gpu {
class Context;
}

namespace nvd::grid {

struct CellsOptions {
  float band = 0.07f;
  int border = 2;  // voxels at the grid edge forced to boundary
  bool fill_holes = true;
  HoleFillingOptions hole_filling;
  CellGraphOptions graph;
};

struct CellsResult {
  BoundaryMask boundary;  // after band/border marking and hole filling
  LabelGrid labels;       // kept cells 0..K-1, -1 elsewhere
  CellGraph graph;
  int components = 0;     // before dropping tiny cells
  double seconds_fill_holes = 0, seconds_components = 0, seconds_graph = 0;
};

CellsResult extractCells(gpu::Context& context, const UdfGrid& udf, const BoundaryMask& boundary,
                         const CellsOptions& options = {});

}  // namespace nvd::grid
