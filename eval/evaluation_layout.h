#pragma once
// The evaluation layout shared by the ground truth and the predictions (notes §5.9):
//   DIR/vertices.ply   one point per vertex (vertex id = point order)
//   DIR/curves.ply     samples of every curve, int property primitive_index = curve id
//   DIR/surfaces.ply   samples of every surface, int property primitive_index = surface id
//   DIR/adj_matrix.txt "FE", one line per surface "s c1 c2 ...", "EV", one line per curve "c v1 v2 ..."
// The authors' extraction writes the same files under <id>/eval/; both forms are accepted.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "eval/chamfer.h"

namespace nvd::eval {

using IndexPairs = std::vector<std::pair<int, int>>;  // sorted, unique

struct EvaluationLayout {
  std::vector<Vec3f> vertices;
  PointGroups curves;     // curves[c]: the samples with primitive_index c (may be empty)
  PointGroups surfaces;   // surfaces[s]: likewise
  IndexPairs fe;          // (surface, curve)
  IndexPairs ev;          // (curve, vertex)
};

struct Adjacency {
  IndexPairs fe;
  IndexPairs ev;
};

// `source` names the input in error messages. Throws nvd::Error on a missing FE/EV header,
// a non-integer or negative token, or EV before FE.
Adjacency parseAdjacencyMatrix(const std::string& text, const std::string& source);
std::string formatAdjacencyMatrix(const EvaluationLayout& layout);

// Groups points by their primitive_index (count = max + 1, gaps stay as empty groups).
// Throws when the index is missing, of the wrong length, or negative.
PointGroups groupByPrimitiveIndex(const std::vector<Vec3f>& points, const std::vector<int>* primitive_index,
                                  const std::string& source);

// DIR itself when it holds any layout file, else DIR/eval when that does, else nullopt.
std::optional<std::string> findLayoutDirectory(const std::string& dir);

// Throws nvd::Error (one line) for a missing directory, a missing file, a PLY error, a
// non-finite coordinate, a missing or negative primitive_index, or a malformed adj_matrix.txt.
EvaluationLayout readEvaluationLayout(const std::string& dir);
// Writes the four files into DIR (created if needed); vertices carry primitive_index = id.
void writeEvaluationLayout(const std::string& dir, const EvaluationLayout& layout);

// Drops empty curves and surfaces, renumbers the rest in order, and rewrites FE/EV; links
// that name a dropped or non-existent primitive or vertex are removed (the reference
// re-indexes predictions the same way).
EvaluationLayout removeEmptyPrimitives(const EvaluationLayout& layout);

size_t pointCount(const PointGroups& groups);
std::vector<Vec3f> pooledPoints(const PointGroups& groups);

}  // namespace nvd::eval
