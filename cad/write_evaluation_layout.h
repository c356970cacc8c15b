#pragma once
// Writes the authors' evaluation layout (reference notes §5.9, §6) into `dir`:
//   vertices.ply  corner points
//   curves.ply    curve samples, 1000 per unit length, int primitive_index = curve index
//   surfaces.ply  surface samples, 10000 per unit area, int primitive_index = surface index
//   adj_matrix.txt  "FE", one line "s c1 c2 ..." per surface, "EV", one line "c v1 v2 ..." per curve
//   gt.json       typed parameters (groundTruthToJson)
// The shape must be triangulated (extractGroundTruth does it).
#include <cstdint>
#include <string>

#include "cad/ground_truth.h"

namespace nvd::cad {

struct EvaluationLayoutSummary {
  size_t surface_samples = 0;
  size_t curve_samples = 0;
};

EvaluationLayoutSummary writeEvaluationLayout(const GroundTruth& gt, const std::string& dir, uint64_t seed = 0,
                                              const std::string& source_path = "");

void writeAdjacencyMatrix(const GroundTruth& gt, const std::string& path);

}  // namespace nvd::cad
