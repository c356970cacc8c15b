#pragma once
// The result of the Fit half of Split-and-Fit, in canonical coordinates: surfaces with the
// band nodes that support them, curves trimmed along the surfaces' common boundaries,
// vertices where curves meet, and the incidences FF, FE, EV, FV.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/grid.h"
#include "fit/primitives/curve.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

struct ReconstructedSurface {
  Surface surface;
  double error = 0;               // mean distance of its support points
  std::vector<size_t> nodes;      // supporting band nodes (cells + growth into the boundary)
  std::vector<int> cells;         // the cells it was fitted on (empty: found in the residue)
  bool from_residue = false;
  bool from_completion = false;   // found where the solid left input points unexplained (fit/complete_model.h)
};

enum class CurveSource { Intersection, CommonBoundary, Cell };
const char* curveSourceName(CurveSource source);

struct ReconstructedCurve {
  Curve curve;                    // trimmed
  CurveSource source = CurveSource::Intersection;
  double error = 0;               // mean distance of its common-boundary points
  size_t inliers = 0;             // common-boundary points within the joint tolerance
  std::vector<int> surfaces;      // FE (sorted)
  std::vector<int> vertices;      // EV (sorted)
};

struct ReconstructedVertex {
  Vec3d position = Vec3d::Zero();
  std::vector<int> curves;        // EV (sorted)
  std::vector<int> surfaces;      // FV (sorted)
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct Reconstruction {
  std::vector<ReconstructedSurface> surfaces;
  std::vector<ReconstructedCurve> curves;
  std::vector<ReconstructedVertex> vertices;
  std::vector<std::pair<int, int>> ff;  // (a, b), a < b, sorted
  // Diagnostics.
  int cells = 0, vertex_cells = 0, curve_cells = 0, surface_cells = 0, unfit_cells = 0, ransac_cells = 0;
  int merged_surfaces = 0, residue_surfaces = 0, snapped_axes = 0;
  int absorbed_fragments = 0;  // surfaces the ones beside them explained (fit/absorb_fragments.cpp)
  int simpler_types = 0;   // surfaces given a simpler type after growing over their face
  int residue_points = 0;  // input points no surface near them explained, given to the residue RANSAC
  double noise = 0;                     // estimated input noise
  std::vector<StageTime> times;
};

// Per grid node (of `nodes`), the index of the surface whose support holds it, -1 for none.
std::vector<int32_t> ownerGrid(const Reconstruction& r, size_t nodes);

// The feet on s.surface of every ceil(n / max_points)-th of its n support nodes: its extent,
// at a cost bounded by max_points.
std::vector<Vec3d> supportFeet(const ReconstructedSurface& s, const UdfGrid& udf, size_t max_points);

}  // namespace nvd::fit
