#pragma once
// The cell graph: which cells touch across the boundary layer, and how strongly.
//
// Rule. Cells never touch directly (boundary voxels separate them), so every cell first grows
// into the surrounding boundary voxels of the band (d <= band) by breadth-first layers of
// 26-neighbours, at most `max_growth` layers, all cells in lockstep; a voxel reached by
// several cells in the same layer goes to the smallest cell id. The contact count of cells
// (a, b) is then the number of 26-neighbour voxel pairs with one voxel grown-labelled a and
// the other b. Why: the authors' raw adjacency (reference notes 5.7) is exactly this count
// over clusters grown into the boundary; the cap keeps cells from linking through thick
// boundary regions (wedges around convex edges, blobs of predicted boundary) while still
// closing the 1-4 voxel layers that separate genuinely adjacent cells.
//
// Tiny cells (< min_cell_voxels) are dropped first: their voxels become -1 and they neither
// grow nor count; the kept cells are renumbered 0..K-1 in their original order.
#include <cstdint>
#include <vector>

#include "core/grid.h"

namespace nvd::grid {

struct CellGraphOptions {
  float band = 0.07f;
  int min_cell_voxels = 10;
  int max_growth = 3;
};

struct CellEdge {
  int a = 0, b = 0;  // a < b
  int64_t contacts = 0;
};

struct DroppedCell {
  int original_id = 0;
  int64_t voxels = 0;
};

struct CellGraph {
  std::vector<int64_t> cell_voxels;  // per kept cell
  std::vector<DroppedCell> dropped;
  std::vector<CellEdge> edges;       // sorted by (a, b)
  LabelGrid grown;                   // kept cells after growth into the boundary layer
};

// labels: component ids 0..count-1 (-1 elsewhere); rewritten in place with the tiny cells
// dropped and the rest renumbered.
CellGraph buildCellGraph(const UdfGrid& udf, LabelGrid& labels, int count, const CellGraphOptions& options = {});

}  // namespace nvd::grid
