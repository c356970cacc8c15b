#pragma once
// The inside/outside labelling of a solid's arrangement cells (fit/brep/build_solid.h, steps 3 and
// 4): the votes of the occupancy nodes and of the oriented points, the area term less the
// points' coverage, the minimum cut, and the repair of non-manifold edges.
#include <TopoDS_Shape.hxx>
#include <map>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/grid.h"
#include "fit/brep/build_solid.h"
#include "fit/brep/solid_arrangement.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

using CellPairMap = std::map<std::pair<int, int>, double>;  // (lower cell, higher cell) -> value

// Each cell's area on the padded box (box_area) and the area between every two adjacent
// cells, both in voxel face areas (h: the grid spacing).
CellPairMap cellAdjacency(Arrangement& a, const TopoDS_Shape& arrangement, double h);

// The occupancy nodes inside [lo, hi], strided to o.max_vote_nodes, vote for their cell.
void castNodeVotes(Arrangement& a, const std::vector<Surface>& surfaces, const Grid3<int8_t>& occupancy,
                   const Vec3d& lo, const Vec3d& hi, const SolidOptions& o);

struct FaceCosts {
  CellPairMap penalty;      // per adjacent pair: the area term less its covered share
  CellPairMap cover_share;  // per adjacent pair: the share of the faces between them that points cover
};
// Oriented points vote inside just behind, outside just in front of their foot point; every
// point marks the face it lies on as covered, which lowers that face's area penalty. Sets the
// cells' neighbours to the penalties.
FaceCosts castPointVotes(Arrangement& a, const std::vector<Surface>& surfaces, const PointCloud& points,
                         const CellPairMap& shared, double h, const SolidOptions& o);

// The minimum cut of the votes and penalties (w: o.area_weight): inside per cell; `unlabelled`
// counts the cells no vote reached.
std::vector<bool> minimumCutLabels(const Arrangement& a, const FaceCosts& costs, double w, int& unlabelled);

// Edges where more than two labelled boundaries meet: the cheapest cell around each is flipped,
// at most max_repairs times. Returns the flips.
int repairNonManifoldEdges(const TopoDS_Shape& arrangement, const Arrangement& a, std::vector<bool>& inside, double w,
                           int max_repairs);

}  // namespace nvd::fit
