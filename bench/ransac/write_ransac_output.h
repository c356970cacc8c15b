#pragma once
// Writes a RANSAC result as the evaluation layout (eval/evaluation_layout.h) plus
// shapes.json. Efficient RANSAC yields surfaces only: each shape's surface samples are its
// assigned input points projected onto the shape, surface id = detection order; vertices.ply
// and curves.ply are written empty and adj_matrix.txt carries no FE/EV links.
#include <string>
#include <vector>

#include "bench/ransac/detect_shapes.h"
#include "core/frame.h"

namespace nvd::ransac {

struct RunDescription {
  std::string input;
  std::string params;
  uint32_t seed = 0;
  size_t point_count = 0;
};

// `user_shapes` are result.shapes mapped to the input's frame; `user_points` the input points.
void writeRansacOutput(const std::string& dir, const RunDescription& run, const RansacResult& result,
                       const std::vector<RansacShape>& user_shapes, const std::vector<Vec3d>& user_points,
                       const CanonicalFrame& frame);

}  // namespace nvd::ransac
