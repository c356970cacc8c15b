#include "fit/brep/solid_arrangement.h"

#include <BOPTools_AlgoTools3D.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <thread>

#include "fit/brep/shape_measures.h"

namespace nvd::fit {

namespace {

gp_Pnt pnt(const Vec3d& v) { return gp_Pnt(v.x(), v.y(), v.z()); }
Vec3d vec(const gp_Pnt& p) { return Vec3d(p.X(), p.Y(), p.Z()); }

}  // namespace

std::string signKey(const std::vector<Surface>& s, const Vec3d& p) {
  std::string key(s.size(), '-');
  for (size_t i = 0; i < s.size(); ++i)
    if (surfaceSide(s[i], p) > 0) key[i] = '+';
  return key;
}

bool interiorPoint(ArrangementCell& cell, const Handle(IntTools_Context)& context, double step, Vec3d& out) {
  std::vector<std::pair<double, TopoDS_Face>> faces;
  for (TopExp_Explorer ex(cell.solid, TopAbs_FACE); ex.More(); ex.Next())
    faces.push_back({areaOf(ex.Current()), TopoDS::Face(ex.Current())});
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (!cell.classifier) cell.classifier = std::make_unique<BRepClass3d_SolidClassifier>(cell.solid);
  for (size_t f = 0; f < faces.size() && f < 4; ++f) {
    const TopoDS_Face& face = faces[f].second;
    gp_Pnt P;
    gp_Pnt2d uv;
    try {
      if (BOPTools_AlgoTools3D::PointInFace(face, P, uv, context) != 0) continue;
    } catch (const Standard_Failure&) {
      continue;
    }
    BRepAdaptor_Surface surface(face);
    gp_Pnt Q;
    gp_Vec du, dv;
    surface.D1(uv.X(), uv.Y(), Q, du, dv);
    gp_Vec n = du.Crossed(dv);
    if (n.Magnitude() < 1e-12) continue;
    n.Normalize();
    if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
    for (double eps = step; eps > step * 1e-3; eps *= 0.3) {
      const gp_Pnt X = P.Translated(-eps * n);
      cell.classifier->Perform(X, 1e-9);
      if (cell.classifier->State() == TopAbs_IN) {
        out = vec(X);
        return true;
      }
    }
  }
  return false;
}

std::vector<int> Arrangement::locateAll(const std::vector<Surface>& s, const std::vector<Vec3d>& points, bool parallel) {
  std::vector<int> found(points.size(), -1);
  std::vector<const std::vector<int>*> candidates(points.size(), nullptr);
  auto keyPass = [&](size_t i) {
    const auto it = by_key.find(signKey(s, points[i]));
    if (it == by_key.end()) return;
    if (it->second.size() == 1) {
      found[i] = it->second[0];
      return;
    }
    const gp_Pnt P = pnt(points[i]);
    int in_box = 0;
    for (int c : it->second)
      if (!cells[c].box.IsOut(P)) ++in_box, found[i] = c;
    if (in_box > 1) found[i] = -1, candidates[i] = &it->second;
  };
  std::vector<size_t> tested;
  if (parallel) tbb::parallel_for(size_t(0), points.size(), keyPass);
  else for (size_t i = 0; i < points.size(); ++i) keyPass(i);
  for (size_t i = 0; i < points.size(); ++i)
    if (candidates[i]) {
      if (classifications + long(tested.size()) >= max_classifications) {
        out_of_budget = true;
        break;
      }
      tested.push_back(i);
    }
  classifications += long(tested.size());
  // The cells' own classifiers serve the calling thread; other threads make their own
  // (a classifier keeps state between calls).
  for (size_t i : tested)
    for (int c : *candidates[i])
      if (!cells[c].classifier) cells[c].classifier = std::make_unique<BRepClass3d_SolidClassifier>(cells[c].solid);
  const std::thread::id caller = std::this_thread::get_id();
  tbb::enumerable_thread_specific<std::vector<std::unique_ptr<BRepClass3d_SolidClassifier>>> own;
  auto inCell = [&](int c, const gp_Pnt& P) {
    BRepClass3d_SolidClassifier* classifier = cells[c].classifier.get();
    if (std::this_thread::get_id() != caller) {
      auto& mine = own.local();
      if (mine.empty()) mine.resize(cells.size());
      if (!mine[c]) mine[c] = std::make_unique<BRepClass3d_SolidClassifier>(cells[c].solid);
      classifier = mine[c].get();
    }
    classifier->Perform(P, 1e-9);
    return classifier->State() == TopAbs_IN;
  };
  constexpr size_t kRun = 1024;
  auto testRun = [&](size_t run) {
    std::unordered_map<const std::vector<int>*, int> last;  // per sign key: the cell found last
    for (size_t t = run * kRun; t < std::min(tested.size(), (run + 1) * kRun); ++t) {
      const size_t i = tested[t];
      const gp_Pnt P = pnt(points[i]);
      const std::vector<int>& cs = *candidates[i];
      const auto hit = last.find(&cs);
      const int tried = hit == last.end() ? -1 : hit->second;
      if (tried >= 0 && !cells[tried].box.IsOut(P) && inCell(tried, P)) {
        found[i] = tried;
        continue;
      }
      for (int c : cs) {
        if (c == tried || cells[c].box.IsOut(P)) continue;
        if (inCell(c, P)) {
          found[i] = last[&cs] = c;
          break;
        }
      }
    }
  };
  const size_t runs = (tested.size() + kRun - 1) / kRun;
  if (parallel) tbb::parallel_for(size_t(0), runs, testRun);
  else for (size_t r = 0; r < runs; ++r) testRun(r);
  return found;
}

bool isBoundaryFace(const Arrangement& a, int f, const std::vector<bool>& inside) {
  const TopTools_ListOfShape& sol = a.face_cells(f + 1);
  int c[2] = {-1, -1}, n = 0;
  for (TopTools_ListIteratorOfListOfShape it(sol); it.More(); it.Next()) {
    const int idx = a.cell_map.FindIndex(it.Value()) - 1;
    if (idx < 0 || (n == 1 && idx == c[0])) continue;
    if (n < 2) c[n++] = idx;
  }
  if (n == 0) return false;
  if (n == 1) return inside[c[0]];
  return inside[c[0]] != inside[c[1]];
}

int boundaryCount(const Arrangement& a, const std::vector<int>& faces, const std::vector<bool>& inside) {
  int k = 0;
  for (int f : faces) k += isBoundaryFace(a, f, inside) ? 1 : 0;
  return k;
}

std::vector<int> cellsOfFaces(const Arrangement& a, const std::vector<int>& faces) {
  std::vector<int> out;
  for (int f : faces)
    for (TopTools_ListIteratorOfListOfShape it(a.face_cells(f + 1)); it.More(); it.Next()) {
      const int idx = a.cell_map.FindIndex(it.Value()) - 1;
      if (idx >= 0) out.push_back(idx);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace nvd::fit
