#pragma once
// One primitive found by CGAL's Efficient RANSAC, with its typed parameters copied out of
// CGAL so the rest of the baseline (projection, layout, JSON) needs no CGAL header.
// Parameters are in whatever frame the shape was detected or transformed into.
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/geometry.h"

namespace nvd::ransac {

enum class ShapeType { Plane, Cylinder, Cone, Sphere, Torus };

const char* shapeTypeName(ShapeType type);

struct RansacShape {
  ShapeType type = ShapeType::Plane;
  Vec3d location = Vec3d::Zero();  // plane: a point on it; cylinder: a point on the axis;
                                   // cone: apex; sphere, torus: centre
  Vec3d axis = Vec3d::UnitZ();     // plane: unit normal; cylinder/torus: unit axis;
                                   // cone: unit axis pointing from the apex into the cone
  double radius = 0.0;             // cylinder, sphere; torus: major radius
  double minor_radius = 0.0;       // torus
  double half_angle = 0.0;         // cone, radians, between axis and surface
  std::vector<size_t> assigned;    // indices into the input points
};

// The closest point of the shape's (untrimmed) surface to p.
Vec3d projectOntoShape(const RansacShape& shape, const Vec3d& p);
// |p - projectOntoShape(p)|.
double distanceToShape(const RansacShape& shape, const Vec3d& p);

// The same shape in user coordinates, given the frame it was detected in (canonical).
RansacShape shapeToUser(const RansacShape& canonical, const CanonicalFrame& frame);

}  // namespace nvd::ransac
