#pragma once
// How far estimated normals are from reference ones (true normals of a sampled CAD part):
// the unsigned angle (the direction, whatever the sign) over all points and over the points
// near an edge, and the share whose sign disagrees where the direction is right (within
// `signed_within_degrees`: a normal at right angles to the true one has no meaningful sign, and
// its error is the angle's). A point is within `edge_distance` of an
// edge when a sample whose reference normal differs from its own by more than
// `edge_angle_degrees` lies within twice that distance: the edge runs between the two.
#include <vector>

#include "core/geometry.h"

namespace nvd::normals {

struct NormalAccuracy {
  double median_degrees = 0, p95_degrees = 0;            // all points
  double edge_median_degrees = 0, edge_p95_degrees = 0;  // points near an edge
  size_t edge_points = 0;
  double flipped_share = 0;  // estimated . reference < 0 with the direction right, of all points
};

NormalAccuracy normalAccuracy(const std::vector<Vec3f>& points, const std::vector<Vec3f>& estimated,
                              const std::vector<Vec3f>& reference, double edge_distance,
                              double edge_angle_degrees = 30, double signed_within_degrees = 45);

}  // namespace nvd::normals
