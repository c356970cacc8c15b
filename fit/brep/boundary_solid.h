#pragma once
// The fast merge of a solid's inside cells (fit/brep/build_solid.h, step 5).
#include <TopoDS_Shape.hxx>
#include <optional>
#include <string>
#include <vector>

namespace nvd::fit {

// The solid bounded by `faces` (oriented outward, sharing edges): the faces split into
// edge-connected groups, one shell each; a shell of positive volume is a component's outer
// boundary, one of negative volume a cavity, which goes into the component containing it.
// A compound of the components' solids; nullopt when an edge is used by more than two faces
// or by one, or the result fails checkRepaired.
// components: the bodies found; why: what failed; repaired: the repair checkRepaired made.
std::optional<TopoDS_Shape> boundarySolid(const std::vector<TopoDS_Shape>& faces, double h, int& components,
                                          std::string& why, std::string& repaired);

}  // namespace nvd::fit
