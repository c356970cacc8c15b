#pragma once
// The least-squares plane of 3-D points as a frame, and the points' 2-D coordinates in it:
// where the circle and ellipse fits solve their algebraic start.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry.h"

namespace nvd::fit {

struct PlaneFrame {
  Vec3d origin = Vec3d::Zero();  // the points' centroid
  Vec3d u = Vec3d::UnitX();      // unit, the direction of most spread
  Vec3d normal = Vec3d::UnitZ(); // unit, the direction of least spread
  Vec3d v = Vec3d::UnitY();      // normal x u
  std::vector<Eigen::Vector2d> coordinates;  // per point: ((p - origin).u, (p - origin).v)

  Vec3d pointAt(const Eigen::Vector2d& xy) const { return origin + xy.x() * u + xy.y() * v; }
};

// The PCA plane of `points` (the normal the scatter's least eigenvector); nullopt for no
// points, a non-finite centroid, or coincident or collinear points (no plane).
std::optional<PlaneFrame> pcaPlaneFrame(const std::vector<Vec3d>& points);

}  // namespace nvd::fit
