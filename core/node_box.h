#pragma once
// A cube of edge^3 nodes of the R^3 node grid of core/grid.h, starting at global node `first`
// (local node (a,b,c) is global node first + (a,b,c)). A box may reach past the grid (a
// patch plus a margin at the grid's border): its nodes outside [0,R)^3 are no grid nodes,
// and the stages that evaluate a box say what they store there. Stored as a Grid3 of
// resolution `edge` in the same C order.
#include <array>

namespace nvd {

struct NodeBox {
  std::array<int, 3> first{0, 0, 0};
  int edge = 0;

  static NodeBox wholeGrid(int resolution) { return NodeBox{{0, 0, 0}, resolution}; }
  // Whether local node (a,b,c) is a node of the R^3 grid.
  bool inGrid(int a, int b, int c, int resolution) const {
    const int i = first[0] + a, j = first[1] + b, k = first[2] + c;
    return i >= 0 && j >= 0 && k >= 0 && i < resolution && j < resolution && k < resolution;
  }
};

}  // namespace nvd
