#include "grid/cells.h"

#include <chrono>

#include "grid/ccl.h"

namespace nvd::grid {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

CellsResult extractCells(gpu::Context& context, const UdfGrid& udf, const BoundaryMask& boundary, const CellsOptions& o) {
  CellsResult r;
  auto t0 = std::chrono::steady_clock::now();
  r.boundary = markBandAndBorder(udf, boundary, o.band, o.border);
  if (o.fill_holes) {
    HoleFillingOptions h = o.hole_filling;
    h.band = o.band;
    r.boundary = fillHolesAlongRays(context, udf, r.boundary, h);
  }
  r.seconds_fill_holes = since(t0);
  t0 = std::chrono::steady_clock::now();
  Grid3<uint8_t> cells(udf.resolution, 1);
  for (size_t v = 0; v < cells.data.size(); ++v) cells.data[v] = r.boundary.data[v] ? 0 : 1;
  Components c = labelComponents(context, cells);
  r.components = c.count;
  r.labels = std::move(c.labels);
  r.seconds_components = since(t0);
  t0 = std::chrono::steady_clock::now();
  CellGraphOptions g = o.graph;
  g.band = o.band;
  r.graph = buildCellGraph(udf, r.labels, r.components, g);
  r.seconds_graph = since(t0);
  return r;
}

}  // namespace nvd::grid
