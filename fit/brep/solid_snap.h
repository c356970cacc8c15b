#pragma once
// The solid's surfaces before the arrangement (fit/brep/build_solid.h, steps 0 and 1): near-identical
// surfaces kept once, near-tangent neighbours snapped into exact contact.
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

// Whether a and b are one surface within `tol` (distance) and `angle` (radians).
bool sameSurface(const Surface& a, const Surface& b, double tol, double angle);

// Moves cylinders, tori and spheres into exact tangency with the planes (and tori onto the
// cylinders) they nearly touch. Planes are the anchors and never move. Returns how many moved.
int snapTangencies(std::vector<Surface>& s, double tol, double angle);

// The surfaces an arrangement is built from: the input's typed surfaces, each group of
// near-identical ones once (one face split in two, a surface found twice, would give sliver
// cells), with the group's supports joined.
struct DistinctSurfaces {
  std::vector<Surface> surfaces;
  std::vector<int> input_index;             // per surface: its index in the input
  std::vector<std::vector<Vec3d>> support;  // per surface: empty when unrestricted
  int duplicates = 0;                       // input surfaces dropped as a kept one's duplicate
};
DistinctSurfaces distinctSurfaces(const std::vector<Surface>& input, const std::vector<std::vector<Vec3d>>& supports,
                                  double tol);

}  // namespace nvd::fit
