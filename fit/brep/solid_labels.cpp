#include "fit/brep/solid_labels.h"

#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/kd_tree.h"
#include "fit/brep/max_flow.h"
#include "fit/brep/shape_measures.h"

namespace nvd::fit {

namespace {

// The cost of labelling cell c inside (its outside votes, its area on the box) and outside.
double costIn(const ArrangementCell& c, double w) { return c.vote_out + w * c.box_area; }
double costOut(const ArrangementCell& c) { return c.vote_in; }

// The side of the coverage grid: the points' median spacing, at least a voxel.
double coverCell(const PointCloud& points, double h) {
  const KdTree tree(points.points);
  std::vector<float> nn;
  const size_t step = std::max<size_t>(1, points.size() / 2000);
  for (size_t n = 0; n < points.size(); n += step) nn.push_back(std::sqrt(tree.nearest(points.points[n], int(n)).first));
  std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
  return std::max(h, 1.5 * double(nn[nn.size() / 2]));
}

uint64_t coverKey(const Vec3d& foot, double cover_cell) {
  const Eigen::Vector3i q = (foot / cover_cell).array().floor().cast<int>();
  return (uint64_t(uint32_t(q.x() + (1 << 20))) << 42) ^ (uint64_t(uint32_t(q.y() + (1 << 20))) << 21) ^
         uint64_t(uint32_t(q.z() + (1 << 20)));
}

}  // namespace

CellPairMap cellAdjacency(Arrangement& a, const TopoDS_Shape& arrangement, double h) {
  TopExp::MapShapesAndUniqueAncestors(arrangement, TopAbs_FACE, TopAbs_SOLID, a.face_cells);
  const double inv_h2 = 1.0 / (h * h);
  CellPairMap shared;
  for (int f = 1; f <= a.face_cells.Extent(); ++f) {
    std::vector<int> cs;
    for (TopTools_ListIteratorOfListOfShape it(a.face_cells(f)); it.More(); it.Next()) {
      const int idx = a.cell_map.FindIndex(it.Value()) - 1;
      if (idx >= 0 && std::find(cs.begin(), cs.end(), idx) == cs.end()) cs.push_back(idx);
    }
    if (cs.empty()) continue;
    const double area = areaOf(a.face_cells.FindKey(f)) * inv_h2;  // in voxel face areas
    if (cs.size() == 1) a.cells[cs[0]].box_area += area;
    else shared[{std::min(cs[0], cs[1]), std::max(cs[0], cs[1])}] += area;
  }
  return shared;
}

void castNodeVotes(Arrangement& a, const std::vector<Surface>& surfaces, const Grid3<int8_t>& occupancy,
                   const Vec3d& lo, const Vec3d& hi, const SolidOptions& o) {
  const int R = occupancy.resolution;
  int stride = 1;
  while (double(R / stride) * (R / stride) * (R / stride) > double(o.max_vote_nodes)) ++stride;
  const double node_weight = double(stride) * stride * stride;
  std::vector<Vec3d> nodes;
  std::vector<bool> inside;
  for (int i = 0; i < R; i += stride)
    for (int j = 0; j < R; j += stride)
      for (int k = 0; k < R; k += stride) {
        const int8_t v = occupancy.at(i, j, k);
        if (v == 0) continue;
        const Vec3d p = occupancy.position(i, j, k);
        if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
        nodes.push_back(p);
        inside.push_back(v > 0);
      }
  const std::vector<int> cell_of = a.locateAll(surfaces, nodes, o.parallel_votes);
  for (size_t n = 0; n < nodes.size(); ++n)
    if (cell_of[n] >= 0) (inside[n] ? a.cells[cell_of[n]].vote_in : a.cells[cell_of[n]].vote_out) += node_weight;
}

FaceCosts castPointVotes(Arrangement& a, const std::vector<Surface>& surfaces, const PointCloud& points,
                         const CellPairMap& shared, double h, const SolidOptions& o) {
  // The coverage grid's cells, of the points' spacing, that the points' feet fall in.
  std::map<std::pair<int, int>, std::unordered_set<uint64_t>> covered;
  double cover_cell = h;
  if (!points.points.empty()) {
    cover_cell = coverCell(points, h);
    const bool oriented = points.hasNormals() && o.point_weight > 0;
    const double delta = o.point_offset_voxels * h;
    struct Foot {
      size_t query;  // its two points: query (just behind) and query + 1 (just in front)
      Vec3d foot;
      double agreement;
    };
    std::vector<Foot> feet;
    std::vector<Vec3d> queries;
    for (size_t n = 0; n < points.size(); ++n) {
      const Vec3d p = points.points[n].cast<double>();
      int best = -1;
      double best_d = o.point_reach_voxels * h, second_d = std::numeric_limits<double>::infinity();
      for (size_t s = 0; s < surfaces.size(); ++s) {
        const double d = surfaceDistance(surfaces[s], p);
        if (d < best_d) second_d = best_d, best_d = d, best = int(s);
        else if (d < second_d) second_d = d;
      }
      // Near an edge the foot on one surface may lie past the face, over the other's cell.
      if (best < 0 || second_d - best_d < o.edge_margin_voxels * h) continue;
      const Vec3d foot = closestSurfacePoint(surfaces[best], p);
      Vec3d ns = surfaceNormal(surfaces[best], p);
      const double agreement = points.hasNormals() ? ns.dot(points.normals[n].cast<double>().normalized()) : 0.0;
      if (agreement < 0) ns = -ns;
      feet.push_back({queries.size(), foot, agreement});
      queries.push_back(foot - delta * ns);
      queries.push_back(foot + delta * ns);
    }
    const std::vector<int> cell_of = a.locateAll(surfaces, queries, o.parallel_votes);
    for (const Foot& f : feet) {
      const int cin = cell_of[f.query], cout = cell_of[f.query + 1];
      if (oriented && std::abs(f.agreement) >= o.min_normal_agreement) {
        if (cin >= 0) a.cells[cin].vote_in += o.point_weight;
        if (cout >= 0) a.cells[cout].vote_out += o.point_weight;
      }
      if (cin >= 0 && cout >= 0 && cin != cout)
        covered[{std::min(cin, cout), std::max(cin, cout)}].insert(coverKey(f.foot, cover_cell));
    }
  }
  // Area penalty per pair, less the covered part.
  FaceCosts costs;
  const double cover_voxels = (cover_cell / h) * (cover_cell / h);
  for (const auto& [pair, area] : shared) {
    double f = 0;
    const auto it = covered.find(pair);
    if (it != covered.end() && area > 0) f = std::min(1.0, o.coverage_gain * double(it->second.size()) * cover_voxels / area);
    costs.penalty[pair] = o.area_weight * area * (1.0 - f);
    costs.cover_share[pair] = f;
  }
  for (ArrangementCell& cell : a.cells) cell.neighbours.clear();
  for (const auto& [pair, cost] : costs.penalty) {
    a.cells[pair.first].neighbours.push_back({pair.second, cost});
    a.cells[pair.second].neighbours.push_back({pair.first, cost});
  }
  return costs;
}

std::vector<bool> minimumCutLabels(const Arrangement& a, const FaceCosts& costs, double w, int& unlabelled) {
  // Source = inside.
  const int nc = int(a.cells.size());
  MaxFlow flow(nc + 2);
  const int S = nc, T = nc + 1;
  for (int c = 0; c < nc; ++c) {
    const ArrangementCell& cell = a.cells[c];
    if (costOut(cell) > 0) flow.add(S, c, costOut(cell), 0);
    if (costIn(cell, w) > 0) flow.add(c, T, costIn(cell, w), 0);
    if (cell.vote_in + cell.vote_out == 0) ++unlabelled;
  }
  for (const auto& [pair, cost] : costs.penalty)
    if (cost > 0) flow.add(pair.first, pair.second, cost, cost);
  flow.run(S, T);
  const std::vector<bool> side = flow.sourceSide(S);
  std::vector<bool> inside(nc);
  for (int c = 0; c < nc; ++c) inside[c] = side[c];
  return inside;
}

int repairNonManifoldEdges(const TopoDS_Shape& arrangement, const Arrangement& a, std::vector<bool>& inside, double w,
                           int max_repairs) {
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndUniqueAncestors(arrangement, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<std::vector<int>> ef(edge_faces.Extent());
  for (int e = 1; e <= edge_faces.Extent(); ++e) {
    if (BRep_Tool::Degenerated(TopoDS::Edge(edge_faces.FindKey(e)))) continue;
    for (TopTools_ListIteratorOfListOfShape it(edge_faces(e)); it.More(); it.Next()) {
      const int f = a.face_cells.FindIndex(it.Value()) - 1;
      if (f >= 0) ef[e - 1].push_back(f);
    }
  }
  auto flipCost = [&](int c) {
    const ArrangementCell& cell = a.cells[c];
    double d = inside[c] ? costOut(cell) - costIn(cell, w) : costIn(cell, w) - costOut(cell);
    for (const auto& [n, cost] : cell.neighbours) d += cost * ((inside[c] == inside[n]) ? 1.0 : -1.0);
    return d;
  };
  int repairs = 0;
  bool changed = true;
  while (changed && repairs < max_repairs) {
    changed = false;
    for (const auto& faces : ef) {
      if (faces.size() < 4) continue;
      const int count = boundaryCount(a, faces, inside);
      if (count <= 2) continue;
      // The cheapest flip that lowers the count (around an edge of six or more faces one
      // flip may not reach two; the next pass takes it further).
      int best = -1;
      double best_cost = std::numeric_limits<double>::infinity();
      for (int c : cellsOfFaces(a, faces)) {
        inside[c] = !inside[c];
        const bool ok = boundaryCount(a, faces, inside) < count;
        inside[c] = !inside[c];
        if (!ok) continue;
        const double cost = flipCost(c);
        if (cost < best_cost) best_cost = cost, best = c;
      }
      if (best < 0) continue;
      inside[best] = !inside[best];
      ++repairs;
      changed = true;
      if (repairs >= max_repairs) break;
    }
  }
  return repairs;
}

}  // namespace nvd::fit
