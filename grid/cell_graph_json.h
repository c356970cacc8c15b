#pragma once
// The cell graph as JSON for inspection (`nvd cells -o DIR` writes DIR/graph.json).
#include <string>

#include "grid/cells.h"

namespace nvd::grid {

std::string cellGraphJson(const CellsResult& cells, const CellsOptions& options);

}  // namespace nvd::grid
