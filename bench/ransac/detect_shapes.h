#pragma once
// CGAL 5.5 Efficient RANSAC (Schnabel et al. 2007) with plane, cylinder, cone, sphere and
// torus factories, on points in the canonical frame.
//
// Determinism: CGAL's RANSAC draws every random number (octree subsets in preprocess,
// minimal samples, candidate scoring subsets) from CGAL::get_default_random(), a
// thread-local CGAL::Random that is seeded from the clock unless replaced. detectShapes
// assigns CGAL::get_default_random() = CGAL::Random(seed) on the calling thread before
// set_input(), and runs everything on that thread, so one seed gives one result.
#include <cstdint>
#include <string>
#include <vector>

#include "bench/ransac/ransac_settings.h"
#include "bench/ransac/ransac_shape.h"
#include "core/geometry.h"

namespace nvd::ransac {

struct RansacResult {
  std::string method;               // "CGAL <version> Efficient RANSAC"
  std::vector<RansacShape> shapes;  // in CGAL's detection order, canonical frame
  // The input points in the order CGAL left them: set_input()'s range is reordered in
  // place by preprocess()/detect(), and RansacShape::assigned indexes this order.
  std::vector<Vec3d> points;
  size_t unassigned = 0;
  ResolvedParameters parameters;
  double mean_spacing = 0.0;        // mean distance to the 6 nearest neighbours
  bool normals_estimated = false;
  double normal_seconds = 0.0;
  double detect_seconds = 0.0;
};

// Neighbours used for jet normal estimation when the input has no normals (CGAL's examples
// use 18; the orientation is not needed because RANSAC compares |cos|).
constexpr unsigned kNormalNeighbours = 18;

// `normals` empty, or one (not necessarily unit, unoriented) per point. Throws nvd::Error
// (naming `source`) when there are too few points to estimate spacing and normals.
RansacResult detectShapes(const std::vector<Vec3d>& points, const std::vector<Vec3d>& normals,
                          const RansacSettings& settings, uint32_t seed, const std::string& source);

}  // namespace nvd::ransac
