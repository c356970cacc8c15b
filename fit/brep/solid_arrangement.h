#pragma once
// The cells of a solid's arrangement (fit/brep/build_solid.h, step 2): each closed cell with its box,
// volume, an interior point's sign vector and the votes and neighbours its labelling uses,
// and the location of points in the cells.
#include <BRepClass3d_SolidClassifier.hxx>
#include <Bnd_Box.hxx>
#include <IntTools_Context.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Solid.hxx>
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

struct ArrangementCell {
  TopoDS_Solid solid;
  Bnd_Box box;
  double volume = 0;
  bool has_point = false;
  std::string key;          // sign vector of an interior point
  double vote_in = 0, vote_out = 0;
  double box_area = 0;      // area of its faces on the bounding box
  std::vector<std::pair<int, double>> neighbours;  // (cell, area penalty of the faces between)
  std::unique_ptr<BRepClass3d_SolidClassifier> classifier;
};

// The side of every surface that p lies on, one '+' or '-' each: cells with one key are told
// apart by it alone.
std::string signKey(const std::vector<Surface>& s, const Vec3d& p);

// A point strictly inside the cell: just behind a point inside one of its largest faces.
bool interiorPoint(ArrangementCell& cell, const Handle(IntTools_Context)& context, double step, Vec3d& out);

struct Arrangement {
  std::vector<ArrangementCell> cells;
  std::unordered_map<std::string, std::vector<int>> by_key;
  TopTools_IndexedMapOfShape cell_map;  // solid -> index + 1
  TopTools_IndexedDataMapOfShapeListOfShape face_cells;
  // Point classification near B-spline edges can cost seconds per call (Extrema on the
  // edges); past the budget, ambiguous points are left unlocated.
  long classifications = 0, max_classifications = std::numeric_limits<long>::max();  // points tested
  bool out_of_budget = false;

  // The cell of every point (-1: none, or past the budget), in parallel when `parallel`.
  // A point's sign key names the cells it can be in; where several of them hold it in their
  // boxes, point-in-solid tests decide, and they are the cost here. The cells do not overlap,
  // so the first cell that holds the point is the answer in any order of trying; nearby
  // points usually share it, so each run of points tries the last cell found first. Past the
  // budget (a count of points needing tests, taken in order, so the result depends neither on
  // the machine's speed nor on the threads) points are left unlocated.
  std::vector<int> locateAll(const std::vector<Surface>& s, const std::vector<Vec3d>& points, bool parallel);
};

// Whether arrangement face f (an index into face_cells) separates an inside cell from an
// outside one or from the box's outside.
bool isBoundaryFace(const Arrangement& a, int f, const std::vector<bool>& inside);
// How many of `faces` are boundary faces.
int boundaryCount(const Arrangement& a, const std::vector<int>& faces, const std::vector<bool>& inside);
// The distinct cells on either side of `faces`, sorted.
std::vector<int> cellsOfFaces(const Arrangement& a, const std::vector<int>& faces);

}  // namespace nvd::fit
