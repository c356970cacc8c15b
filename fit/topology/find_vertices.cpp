#include "fit/topology/find_vertices.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace nvd::fit {

namespace {

struct End {
  int curve;
  bool last;  // which end
  Vec3d point;
};

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Moves the trim end of c to the parameter of p, keeping the trim's orientation (a conic's
// parameter is chosen in the period nearest the old end).
void snapEnd(Curve& c, bool last, const Vec3d& p) {
  double t = curveParameter(c, p);
  const double old = last ? c.last : c.first;
  if (c.type == CurveType::Circle || c.type == CurveType::Ellipse) {
    while (t - old > M_PI) t -= 2 * M_PI;
    while (old - t > M_PI) t += 2 * M_PI;
  }
  // The snap may only move the end along the curve by about the distance to the vertex; a
  // flat ellipse's parameter can jump to the far side.
  Curve moved = c;
  (last ? moved.last : moved.first) = t;
  if (!(moved.last > moved.first)) return;
  const double shift = std::abs(curveLength(moved) - curveLength(c));
  const double gap = (curvePoint(c, old) - p).norm();
  if (shift > 2.0 * gap + 1e-9) return;
  c = moved;
}

}  // namespace

std::pair<Vec3d, Vec3d> closestPointsNear(const Curve& a, const Curve& b, const Vec3d& start) {
  Vec3d pa = curvePoint(a, curveParameter(a, start)), pb = curvePoint(b, curveParameter(b, pa));
  for (int it = 0; it < 50; ++it) {
    const Vec3d na = curvePoint(a, curveParameter(a, pb));
    const Vec3d nb = curvePoint(b, curveParameter(b, na));
    const bool settled = (na - pa).norm() < 1e-9 && (nb - pb).norm() < 1e-9;
    pa = na;
    pb = nb;
    if (settled) break;
  }
  return {pa, pb};
}

CurveNetwork findVertices(std::vector<ReconstructedCurve> curves, double radius) {
  CurveNetwork out;
  std::vector<End> ends;
  for (size_t c = 0; c < curves.size(); ++c) {
    const Curve& curve = curves[c].curve;
    if (curve.closed()) continue;
    ends.push_back({int(c), false, curvePoint(curve, curve.first)});
    ends.push_back({int(c), true, curvePoint(curve, curve.last)});
  }
  std::vector<int> parent(ends.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < ends.size(); ++i)
    for (size_t j = i + 1; j < ends.size(); ++j)
      if (ends[i].curve != ends[j].curve && (ends[i].point - ends[j].point).norm() <= radius)
        parent[findRoot(parent, int(i))] = findRoot(parent, int(j));
  std::vector<std::vector<int>> clusters(ends.size());
  for (size_t i = 0; i < ends.size(); ++i) clusters[findRoot(parent, int(i))].push_back(int(i));
  for (const auto& members : clusters) {
    std::set<int> joined;
    Vec3d centre = Vec3d::Zero();
    for (int e : members) {
      joined.insert(ends[e].curve);
      centre += ends[e].point;
    }
    if (joined.size() < 2) continue;
    centre /= double(members.size());
    Vec3d sum = Vec3d::Zero();
    int pairs = 0;
    const std::vector<int> list(joined.begin(), joined.end());
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t j = i + 1; j < list.size(); ++j) {
        const auto [pa, pb] = closestPointsNear(curves[list[i]].curve, curves[list[j]].curve, centre);
        if ((pa - pb).norm() > radius || (0.5 * (pa + pb) - centre).norm() > 2 * radius) continue;
        sum += 0.5 * (pa + pb);
        ++pairs;
      }
    ReconstructedVertex v;
    v.position = pairs ? Vec3d(sum / pairs) : centre;
    const int id = int(out.vertices.size());
    std::set<int> surfaces;
    for (int e : members) {
      ReconstructedCurve& rc = curves[ends[e].curve];
      snapEnd(rc.curve, ends[e].last, v.position);
      if (std::find(rc.vertices.begin(), rc.vertices.end(), id) == rc.vertices.end()) rc.vertices.push_back(id);
      surfaces.insert(rc.surfaces.begin(), rc.surfaces.end());
    }
    v.curves = list;
    v.surfaces.assign(surfaces.begin(), surfaces.end());
    out.vertices.push_back(std::move(v));
  }
  for (auto& c : curves) std::sort(c.vertices.begin(), c.vertices.end());
  out.curves = std::move(curves);
  return out;
}

}  // namespace nvd::fit
