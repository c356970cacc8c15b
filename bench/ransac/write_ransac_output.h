#pragma once
// Writes a RANSAC result as the evaluation layout (eval/evaluation_layout.h) plus
// shapes.json. Efficient RANSAC yields surfaces only: each shape's surface samples are its
// assigned input points projected onto the shape, surface id = detection order; vertices.ply
// and curves.ply are written empty and adj_matrix.txt carries no FE/EV links (eval's writer
// still lists one empty "s" line per surface after FE, as the authors' extraction does).
#include <string>
#include <vector>

#include "bench/ransac/detect_shapes.h"
#include "core/frame.h"

namespace nvd::ransac {

// An assigned point whose projection lies further than this many epsilons (CGAL's own
// refinement tolerance is 3 epsilon) is written unprojected; see write_ransac_output.cpp.
constexpr double kTrustedProjectionEpsilons = 3.0;

struct RunDescription {
  std::string input;
  std::string params;
  uint32_t seed = 0;
  size_t point_count = 0;
};

// `user_shapes` are result.shapes mapped to the input's frame; `user_points` are
// result.points (CGAL's order, which the shapes' indices refer to) in that frame.
void writeRansacOutput(const std::string& dir, const RunDescription& run, const RansacResult& result,
                       const std::vector<RansacShape>& user_shapes, const std::vector<Vec3d>& user_points,
                       const CanonicalFrame& frame);

}  // namespace nvd::ransac
