#include "fit/build_solid.h"

#include <BOPAlgo_CellsBuilder.hxx>
#include <BOPAlgo_MakerVolume.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>

#include <optional>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressScope.hxx>
#include <BOPTools_AlgoTools3D.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <IntTools_Context.hxx>
#include <Precision.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <Eigen/Dense>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "core/kd_tree.h"
#include "core/number_text.h"
#include "fit/occ_geometry.h"
#include "fit/points_on_faces.h"
#include "fit/shape_measures.h"
#include "fit/step_round_trip.h"
#include "fit/unify_faces.h"
#include "fit/unify_faces_per_surface.h"

namespace nvd::fit {

double surfaceSide(const Surface& s, const Vec3d& p) {
  const Vec3d q = p - s.location;
  switch (s.type) {
    case SurfaceType::Plane: return s.axis.dot(q);
    case SurfaceType::Cylinder: return (q - q.dot(s.axis) * s.axis).norm() - s.radius;
    case SurfaceType::Sphere: return q.norm() - s.radius;
    case SurfaceType::Torus: {
      const double z = q.dot(s.axis);
      const double rho = (q - z * s.axis).norm();
      return std::hypot(rho - s.radius, z) - s.minor_radius;
    }
    case SurfaceType::Cone: {
      const bool inside = q.dot(s.axis) > q.norm() * std::cos(s.semi_angle);
      const double d = surfaceDistance(s, p);
      return inside ? -d : d;
    }
    case SurfaceType::Other: break;
  }
  return 0.0;
}

namespace {

using Clock = std::chrono::steady_clock;

gp_Pnt pnt(const Vec3d& v) { return gp_Pnt(v.x(), v.y(), v.z()); }
Vec3d vec(const gp_Pnt& p) { return Vec3d(p.X(), p.Y(), p.Z()); }

// ---- snapping near-tangent pairs --------------------------------------------------------

// Moves cylinders, tori and spheres into exact tangency with the planes (and tori onto the
// cylinders) they nearly touch. Planes are the anchors and never move.
int snapTangencies(std::vector<Surface>& s, double tol, double angle) {
  const double sin_angle = std::sin(angle);
  int snapped = 0;
  auto moved = [&](const Surface& a, const Surface& b) {
    return (a.location - b.location).norm() > 1e-12 || (a.axis - b.axis).norm() > 1e-12 ||
           std::abs(a.radius - b.radius) > 1e-12;
  };
  for (size_t i = 0; i < s.size(); ++i) {
    Surface c = s[i];
    if (c.type == SurfaceType::Cylinder) {
      // Planes parallel to the axis whose distance from it is r within tol.
      std::vector<std::pair<Vec3d, double>> rows;  // n . x = t
      std::vector<Vec3d> normals;
      for (size_t p = 0; p < s.size(); ++p) {
        if (s[p].type != SurfaceType::Plane) continue;
        const Vec3d& n = s[p].axis;
        if (std::abs(n.dot(c.axis)) > sin_angle) continue;
        const double dist = n.dot(c.location - s[p].location);
        if (std::abs(std::abs(dist) - c.radius) > tol) continue;
        const double side = dist >= 0 ? 1.0 : -1.0;
        rows.push_back({n, n.dot(s[p].location) + side * c.radius});
        normals.push_back(n);
      }
      if (rows.empty()) continue;
      // Axis exactly parallel to the planes: perpendicular to their normals.
      Vec3d a = c.axis;
      for (const Vec3d& n : normals) a = (a - a.dot(n) * n).normalized();
      for (const Vec3d& n : normals)
        if (std::abs(a.dot(n)) > 1e-9) a = (a - a.dot(n) * n).normalized();  // second pass (2 planes)
      if (std::abs(a.dot(c.axis)) < std::cos(angle)) continue;
      c.axis = a;
      Eigen::MatrixXd N(rows.size(), 3);
      Eigen::VectorXd r(rows.size());
      for (size_t k = 0; k < rows.size(); ++k) {
        N.row(k) = rows[k].first.transpose();
        r[k] = rows[k].second - rows[k].first.dot(c.location);
      }
      const Eigen::Vector3d delta = N.completeOrthogonalDecomposition().solve(r);
      if (delta.norm() > 2 * tol) continue;
      c.location += delta;
      orthonormalizeFrame(c);
    } else if (c.type == SurfaceType::Sphere) {
      for (size_t p = 0; p < s.size(); ++p) {
        if (s[p].type != SurfaceType::Plane) continue;
        const Vec3d& n = s[p].axis;
        const double dist = n.dot(c.location - s[p].location);
        if (std::abs(std::abs(dist) - c.radius) > tol) continue;
        c.location += ((dist >= 0 ? 1.0 : -1.0) * c.radius - dist) * n;
      }
    } else if (c.type == SurfaceType::Torus) {
      for (size_t p = 0; p < s.size(); ++p) {
        if (s[p].type != SurfaceType::Plane) continue;
        const Vec3d& n = s[p].axis;
        if (n.cross(c.axis).norm() > sin_angle) continue;
        const double dist = n.dot(c.location - s[p].location);
        if (std::abs(std::abs(dist) - c.minor_radius) > tol) continue;
        c.axis = c.axis.dot(n) >= 0 ? n : Vec3d(-n);
        c.location += ((dist >= 0 ? 1.0 : -1.0) * c.minor_radius - dist) * n;
        orthonormalizeFrame(c);
      }
      for (size_t q = 0; q < s.size(); ++q) {
        if (s[q].type != SurfaceType::Cylinder) continue;
        const Surface& y = s[q];
        if (y.axis.cross(c.axis).norm() > sin_angle) continue;
        const Vec3d off = c.location - y.location;
        const Vec3d radial = off - off.dot(y.axis) * y.axis;
        if (radial.norm() > tol) continue;
        const double outer = y.radius + c.minor_radius, inner = y.radius - c.minor_radius;
        const double R = std::abs(c.radius - outer) < std::abs(c.radius - inner) ? outer : inner;
        if (std::abs(c.radius - R) > tol) continue;
        c.location -= radial;
        c.axis = c.axis.dot(y.axis) >= 0 ? y.axis : Vec3d(-y.axis);
        c.radius = R;
        orthonormalizeFrame(c);
      }
    } else {
      continue;
    }
    if (moved(c, s[i])) {
      s[i] = c;
      ++snapped;
    }
  }
  return snapped;
}

bool sameSurface(const Surface& a, const Surface& b, double tol, double angle) {
  if (a.type != b.type) return false;
  const double cos_angle = std::cos(angle);
  const bool parallel = std::abs(a.axis.dot(b.axis)) >= cos_angle;
  const bool same_axis = a.axis.dot(b.axis) >= cos_angle;
  auto axisGap = [&]() {
    const Vec3d d = b.location - a.location;
    return (d - d.dot(a.axis) * a.axis).norm();
  };
  switch (a.type) {
    case SurfaceType::Plane: return parallel && std::abs(a.axis.dot(b.location - a.location)) < tol;
    case SurfaceType::Cylinder: return parallel && axisGap() < tol && std::abs(a.radius - b.radius) < tol;
    case SurfaceType::Sphere: return (a.location - b.location).norm() < tol && std::abs(a.radius - b.radius) < tol;
    case SurfaceType::Cone:
      return same_axis && (a.location - b.location).norm() < tol && std::abs(a.semi_angle - b.semi_angle) < angle;
    case SurfaceType::Torus:
      return parallel && (a.location - b.location).norm() < tol && std::abs(a.radius - b.radius) < tol &&
             std::abs(a.minor_radius - b.minor_radius) < tol;
    case SurfaceType::Other: break;
  }
  return false;
}

// ---- max-flow (Dinic) --------------------------------------------------------------------

class MaxFlow {
 public:
  explicit MaxFlow(int n) : head_(n, -1), level_(n), it_(n) {}
  void add(int a, int b, double cap_ab, double cap_ba) {
    to_.push_back(b), cap_.push_back(cap_ab), next_.push_back(head_[a]), head_[a] = int(to_.size()) - 1;
    to_.push_back(a), cap_.push_back(cap_ba), next_.push_back(head_[b]), head_[b] = int(to_.size()) - 1;
  }
  double run(int s, int t) {
    double flow = 0;
    while (bfs(s, t)) {
      it_ = head_;
      for (double f; (f = dfs(s, t, std::numeric_limits<double>::infinity())) > 0;) flow += f;
    }
    return flow;
  }
  // Nodes reachable from s in the residual graph (after run): the source side of the cut.
  std::vector<bool> sourceSide(int s) const {
    std::vector<bool> seen(head_.size(), false);
    std::vector<int> stack{s};
    seen[s] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int e = head_[v]; e >= 0; e = next_[e])
        if (cap_[e] > kEps && !seen[to_[e]]) seen[to_[e]] = true, stack.push_back(to_[e]);
    }
    return seen;
  }

 private:
  static constexpr double kEps = 1e-12;
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    std::queue<int> q;
    level_[s] = 0;
    q.push(s);
    while (!q.empty()) {
      const int v = q.front();
      q.pop();
      for (int e = head_[v]; e >= 0; e = next_[e])
        if (cap_[e] > kEps && level_[to_[e]] < 0) level_[to_[e]] = level_[v] + 1, q.push(to_[e]);
    }
    return level_[t] >= 0;
  }
  double dfs(int v, int t, double f) {
    if (v == t) return f;
    for (int& e = it_[v]; e >= 0; e = next_[e]) {
      const int w = to_[e];
      if (cap_[e] <= kEps || level_[w] != level_[v] + 1) continue;
      const double got = dfs(w, t, std::min(f, cap_[e]));
      if (got > 0) {
        cap_[e] -= got;
        cap_[e ^ 1] += got;
        return got;
      }
    }
    return 0;
  }
  std::vector<int> head_, level_, it_, to_, next_;
  std::vector<double> cap_;
};

// ---- the cell arrangement ---------------------------------------------------------------

struct Cell {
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

std::string signKey(const std::vector<Surface>& s, const Vec3d& p) {
  std::string key(s.size(), '-');
  for (size_t i = 0; i < s.size(); ++i)
    if (surfaceSide(s[i], p) > 0) key[i] = '+';
  return key;
}

// A point strictly inside the cell: just behind a point inside one of its largest faces.
bool interiorPoint(Cell& cell, const Handle(IntTools_Context)& context, double step, Vec3d& out) {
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

struct Arrangement {
  std::vector<Cell> cells;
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
  std::vector<int> locateAll(const std::vector<Surface>& s, const std::vector<Vec3d>& points, bool parallel) {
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
};

// Boundary faces (with multiplicity of distinct faces) at every edge of the arrangement.
struct EdgeFaces {
  std::vector<std::vector<int>> faces;  // per edge, distinct face indices (into face_cells)
};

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

// checkSolid, and when the solids fail it only in BRepCheck (a self-intersecting wire
// from edges the booleans left a tolerance apart), ShapeFix, then a STEP round trip
// (fit/step_round_trip.h): the first result that checks valid with the same volume replaces
// `shape`, and `repaired` names the repair.
SolidCheck checkRepaired(TopoDS_Shape& shape, double h, std::string* repaired = nullptr) {
  SolidCheck check = checkSolid(shape);
  if (check.valid || check.solids < 1 || !(check.volume > 0)) return check;
  try {
    ShapeFix_Shape fix(shape);
    fix.SetPrecision(Precision::Confusion());
    fix.SetMaxTolerance(0.05 * h);
    fix.Perform();
    const SolidCheck fixed = checkSolid(fix.Shape());
    if (fixed.valid && std::abs(fixed.volume - check.volume) <= 1e-3 * check.volume) {
      shape = fix.Shape();
      if (repaired) *repaired = "ShapeFix";
      return fixed;
    }
  } catch (const Standard_Failure&) {
  }
  // The same shape read back from STEP, with its pcurves and tolerances rebuilt.
  try {
    if (const std::optional<TopoDS_Shape> read = stepRoundTrip(shape)) {
      const SolidCheck back = checkSolid(*read);
      if (back.valid && std::abs(back.volume - check.volume) <= 1e-3 * check.volume) {
        shape = *read;
        if (repaired) *repaired = "a STEP round trip";
        return back;
      }
    }
  } catch (const Standard_Failure&) {
  }
  return check;
}

// The solid bounded by `faces` (oriented outward, sharing edges): the faces split into
// edge-connected groups, one shell each; a shell of positive volume is a component's outer
// boundary, one of negative volume a cavity, which goes into the component containing it.
// A compound of the components' solids; nullopt when an edge is used by more than two faces
// or by one, or the result fails checkRepaired.
std::optional<TopoDS_Shape> boundarySolid(const std::vector<TopoDS_Shape>& faces, double h, int& components,
                                          std::string& why, std::string& repaired) {
  components = 0;
  if (faces.empty()) return why = "no boundary face", std::nullopt;
  std::unordered_map<const void*, std::vector<int>> edge_faces;
  for (size_t f = 0; f < faces.size(); ++f)
    for (TopExp_Explorer ex(faces[f], TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopAbs_Orientation o = ex.Current().Orientation();
      if ((o != TopAbs_FORWARD && o != TopAbs_REVERSED) || BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) continue;
      edge_faces[ex.Current().TShape().get()].push_back(int(f));
    }
  std::vector<int> group(faces.size(), -1);
  std::vector<int> parent(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) parent[f] = int(f);
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [edge, fs] : edge_faces) {
    if (fs.size() != 2) return why = "an edge bounds " + std::to_string(fs.size()) + " boundary faces", std::nullopt;
    parent[root(fs[0])] = root(fs[1]);
  }
  std::map<int, int> group_of_root;
  for (size_t f = 0; f < faces.size(); ++f) {
    const int r = root(int(f));
    const auto it = group_of_root.emplace(r, int(group_of_root.size())).first;
    group[f] = it->second;
  }
  BRep_Builder builder;
  std::vector<TopoDS_Shell> shells(group_of_root.size());
  for (TopoDS_Shell& shell : shells) builder.MakeShell(shell);
  for (size_t f = 0; f < faces.size(); ++f) builder.Add(shells[group[f]], faces[f]);
  std::vector<std::pair<double, int>> outer;  // (volume, shell)
  std::vector<int> cavities;
  for (size_t g = 0; g < shells.size(); ++g) {
    shells[g].Closed(Standard_True);
    TopoDS_Solid one;
    builder.MakeSolid(one);
    builder.Add(one, shells[g]);
    const double v = volumeOf(one);
    if (v > 0) outer.push_back({v, int(g)});
    else cavities.push_back(int(g));
  }
  if (outer.empty()) return why = "no shell of positive volume", std::nullopt;
  components = int(outer.size());
  std::vector<TopoDS_Solid> solids(outer.size());
  for (size_t k = 0; k < outer.size(); ++k) {
    builder.MakeSolid(solids[k]);
    builder.Add(solids[k], shells[outer[k].second]);
  }
  // Each cavity goes into the body whose outer shell holds it (decided before any is added).
  std::vector<std::pair<size_t, int>> placed;  // (body, cavity shell)
  for (int g : cavities) {
    TopExp_Explorer ex(shells[g], TopAbs_VERTEX);
    if (!ex.More()) continue;
    const gp_Pnt P = BRep_Tool::Pnt(TopoDS::Vertex(ex.Current()));
    for (size_t k = 0; k < outer.size(); ++k)
      if (BRepClass3d_SolidClassifier(solids[k], P, 0.01 * h).State() == TopAbs_IN) {
        placed.push_back({k, g});
        break;
      }
  }
  for (const auto& [k, g] : placed) builder.Add(solids[k], shells[g]);
  TopoDS_Compound all;
  builder.MakeCompound(all);
  for (const TopoDS_Solid& solid : solids) builder.Add(all, solid);
  TopoDS_Shape shape = all;
  const SolidCheck check = checkRepaired(shape, h, &repaired);
  if (!check.valid) return why = check.problem, std::nullopt;
  return shape;
}


}  // namespace

std::string solidSummary(const SolidResult& r) {
  const std::string solids = r.solids > 1 ? std::to_string(r.solids) + " valid closed solids, " : "valid closed solid, ";
  std::string text = solids + std::to_string(r.faces) + " faces";
  if (r.points_on_faces >= 0) text += ", " + percentText(r.points_on_faces) + " of the points on them";
  return text + (r.reaches_box ? ", but it reaches the padded box (a surface is missing)" : "");
}

SolidCheck checkSolid(const TopoDS_Shape& shape) {
  SolidCheck c;
  if (shape.IsNull()) {
    c.problem = "no shape";
    return c;
  }
  TopTools_IndexedMapOfShape faces, edges, vertices;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  c.faces = faces.Extent();
  c.edges = edges.Extent();
  c.vertices = vertices.Extent();
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next()) ++c.solids;
  // Uses of each edge by the faces' boundaries. INTERNAL and EXTERNAL edges (curves the
  // booleans left inside a face without splitting it) bound nothing, so they are not counted;
  // a seam counts twice, once per orientation.
  std::unordered_map<const void*, int> edge_uses;
  for (TopExp_Explorer fx(shape, TopAbs_FACE); fx.More(); fx.Next())
    for (TopExp_Explorer ex(fx.Current(), TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopAbs_Orientation o = ex.Current().Orientation();
      if (o != TopAbs_FORWARD && o != TopAbs_REVERSED) continue;
      if (BRep_Tool::Degenerated(TopoDS::Edge(ex.Current()))) continue;
      ++edge_uses[ex.Current().TShape().get()];
    }
  int free_edges = 0, nonmanifold = 0;
  for (const auto& [edge, n] : edge_uses) {
    if (n == 1) ++free_edges;
    if (n > 2) ++nonmanifold;
  }
  c.closed = c.faces > 0 && free_edges == 0;
  c.manifold = nonmanifold == 0;
  bool brep_valid = false;
  try {
    brep_valid = BRepCheck_Analyzer(shape).IsValid();
    if (c.solids > 0) c.volume = volumeOf(shape);
  } catch (const Standard_Failure&) {
    brep_valid = false;
  }
  if (c.solids == 0) c.problem = "no solid";
  else if (!brep_valid) c.problem = "BRepCheck_Analyzer reports an invalid shape";
  else if (!c.closed) c.problem = std::to_string(free_edges) + " free edges";
  else if (!c.manifold) c.problem = std::to_string(nonmanifold) + " non-manifold edges";
  else if (!(c.volume > 0)) c.problem = "volume " + numberText(c.volume) + " is not positive";
  c.valid = c.problem.empty();
  return c;
}

namespace {

// Stops OCC's booleans at a deadline (they poll UserBreak as they go).
class DeadlineProgress : public Message_ProgressIndicator {
 public:
  explicit DeadlineProgress(Clock::time_point deadline) : deadline_(deadline) {}
  Standard_Boolean UserBreak() override { return Clock::now() > deadline_; }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

 private:
  Clock::time_point deadline_;
};


}  // namespace

namespace {

SolidResult buildSolidOnce(const std::vector<Surface>& input, const Grid3<int8_t>& occupancy, const PointCloud& points,
                           const SolidOptions& o, const std::vector<std::vector<Vec3d>>& supports) {
  const auto t0 = Clock::now();
  SolidResult result;
  result.whole_faces = !o.local_faces || supports.empty();
  auto stage_start = t0;
  auto stage = [&](const char* name) {
    const auto now = Clock::now();
    result.stage_seconds.push_back({name, std::chrono::duration<double>(now - stage_start).count()});
    stage_start = now;
  };
  auto finish = [&](const std::string& status) {
    result.status = status;
    result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  const int R = occupancy.resolution;
  if (R < 2 || occupancy.data.size() < occupancy.nodeCount()) return finish("no occupancy grid");
  if (int(input.size()) > o.max_surfaces)
    return finish("too many surfaces for the arrangement (" + std::to_string(input.size()) + " > " +
                  std::to_string(o.max_surfaces) + "): no solid tried");
  const double h = gridSpacing(R);

  // 1. The box: non-outside nodes and the input points, padded.
  BoundingBox extent;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k)
        if (occupancy.at(i, j, k) >= 0) extent.extend(occupancy.position(i, j, k));
  for (const Vec3f& p : points.points) extent.extend(p.cast<double>());
  if (extent.empty()) return finish("the occupancy grid has no inside or unknown node");
  const Vec3d lo = extent.min - Vec3d::Constant(o.pad_voxels * h), hi = extent.max + Vec3d::Constant(o.pad_voxels * h);

  // 2. Snapping.
  std::vector<Surface> surfaces;
  for (const Surface& s : input)
    if (s.type != SurfaceType::Other) surfaces.push_back(s);
  std::vector<int> surface_index;  // into input
  for (size_t i = 0; i < input.size(); ++i)
    if (input[i].type != SurfaceType::Other) surface_index.push_back(int(i));
  // Near-identical surfaces (one face split in two, a surface found twice) would give
  // sliver cells: keep the first of each group.
  // The kept one's support is the group's: each part supports only its piece of the face.
  std::vector<std::vector<Vec3d>> support;  // per kept surface
  {
    std::vector<Surface> unique;
    std::vector<int> unique_index;
    for (size_t i = 0; i < surfaces.size(); ++i) {
      const int k = surface_index[i];
      const std::vector<Vec3d> none;
      const std::vector<Vec3d>& own = size_t(k) < supports.size() ? supports[k] : none;
      int same = -1;
      for (size_t u = 0; u < unique.size() && same < 0; ++u)
        if (sameSurface(unique[u], surfaces[i], 0.05 * h, 1e-4)) same = int(u);
      if (same >= 0) {
        ++result.duplicates;
        // An unrestricted part (no support) leaves the whole group unrestricted.
        if (own.empty() || support[same].empty()) support[same].clear();
        else support[same].insert(support[same].end(), own.begin(), own.end());
        continue;
      }
      unique.push_back(surfaces[i]);
      unique_index.push_back(k);
      support.push_back(own);
    }
    surfaces.swap(unique);
    surface_index.swap(unique_index);
  }
  if (o.snap_voxels > 0) result.snapped = snapTangencies(surfaces, o.snap_voxels * h, o.snap_angle);
  result.snapped_surfaces = input;
  for (size_t i = 0; i < surfaces.size(); ++i) result.snapped_surfaces[surface_index[i]] = surfaces[i];

  // 3. Faces bounded by the box.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(pnt(lo), pnt(hi)).Shape();
  TopTools_ListOfShape arguments;
  arguments.Append(box);
  TopoDS_Compound all_faces;
  BRep_Builder builder;
  builder.MakeCompound(all_faces);
  for (size_t i = 0; i < surfaces.size(); ++i) {
    try {
      Handle(Geom_Surface) g = o.local_faces ? toLocalOccSurface(surfaces[i], support[i], o.local_margin_voxels * h)
                                   : toBoundedOccSurface(surfaces[i]);
      if (g.IsNull()) continue;
      BRepBuilderAPI_MakeFace mf(g, Precision::Confusion());
      if (!mf.IsDone()) continue;
      BRepAlgoAPI_Common common(mf.Face(), box);
      if (common.HasErrors()) continue;
      bool any = false;
      for (TopExp_Explorer ex(common.Shape(), TopAbs_FACE); ex.More(); ex.Next()) {
        arguments.Append(ex.Current());
        builder.Add(all_faces, ex.Current());
        any = true;
      }
      if (any) ++result.input_faces;
    } catch (const Standard_Failure&) {
    }
  }
  result.shape = all_faces;
  if (result.input_faces == 0) return finish("no surface crosses the part's box");

  stage("faces");
  // 4. The arrangement.
  BOPAlgo_MakerVolume maker;
  maker.SetArguments(arguments);
  maker.SetIntersect(true);
  maker.SetAvoidInternalShapes(true);
  maker.SetRunParallel(o.parallel);
  if (o.fuzzy > 0) maker.SetFuzzyValue(o.fuzzy);
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.max_seconds));
  Handle(DeadlineProgress) progress = new DeadlineProgress(deadline);
  try {
    maker.Perform(progress->Start());
  } catch (const Standard_Failure& e) {
    return finish(std::string("BOPAlgo_MakerVolume raised ") + e.GetMessageString());
  }
  if (Clock::now() > deadline)
    return finish("the arrangement of " + std::to_string(result.input_faces) + " faces ran past the " +
                  numberText(o.max_seconds) + " s budget: no solid");
  if (maker.HasErrors()) return finish("BOPAlgo_MakerVolume failed on " + std::to_string(result.input_faces) + " faces");
  const TopoDS_Shape arrangement = maker.Shape();

  stage("arrangement");
  Arrangement a;
  a.max_classifications = o.max_classifications;
  TopExp::MapShapes(arrangement, TopAbs_SOLID, a.cell_map);
  const int nc = a.cell_map.Extent();
  if (nc > o.max_cells)
    return finish("the arrangement has " + std::to_string(nc) + " cells (> " + std::to_string(o.max_cells) +
                  "): too large to label, no solid");
  result.cells = nc;
  if (nc == 0) return finish("the arrangement has no cell");
  a.cells.resize(nc);
  // Each cell on its own (an IntTools_Context per thread: it caches), keyed in order after.
  tbb::enumerable_thread_specific<Handle(IntTools_Context)> contexts([] { return new IntTools_Context(); });
  std::atomic<bool> late{false};
  auto prepareCell = [&](int c) {
    Cell& cell = a.cells[c];
    cell.solid = TopoDS::Solid(a.cell_map(c + 1));
    BRepBndLib::Add(cell.solid, cell.box);
    cell.box.Enlarge(1e-7);
    cell.volume = volumeOf(cell.solid);
    Vec3d p;
    if (Clock::now() > deadline) {
      late = true;
      return;
    }
    if (interiorPoint(cell, contexts.local(), 0.3 * h, p)) {
      cell.has_point = true;
      cell.key = signKey(surfaces, p);
    }
  };
  if (o.parallel_votes) tbb::parallel_for(0, nc, prepareCell);
  else for (int c = 0; c < nc; ++c) prepareCell(c);
  if (late) a.out_of_budget = true;
  for (int c = 0; c < nc; ++c)
    if (a.cells[c].has_point) a.by_key[a.cells[c].key].push_back(c);
  stage("cells");
  // Adjacency and box faces.
  TopExp::MapShapesAndUniqueAncestors(arrangement, TopAbs_FACE, TopAbs_SOLID, a.face_cells);
  const double inv_h2 = 1.0 / (h * h);
  std::map<std::pair<int, int>, double> shared;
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
  for (const auto& [pair, area] : shared) {
    a.cells[pair.first].neighbours.push_back({pair.second, area});
    a.cells[pair.second].neighbours.push_back({pair.first, area});
  }

  // 5. Votes: occupancy nodes (strided to max_vote_nodes) and oriented points.
  int stride = 1;
  while (double(R / stride) * (R / stride) * (R / stride) > double(o.max_vote_nodes)) ++stride;
  const double node_weight = double(stride) * stride * stride;
  {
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
  // Oriented points vote inside just behind, outside just in front of their foot point; every
  // point marks the face it lies on as covered (the coverage grid's cells, of the points'
  // spacing, that its feet fall in), which lowers that face's area penalty.
  std::map<std::pair<int, int>, std::unordered_set<uint64_t>> covered;
  double cover_cell = h;
  if (!points.points.empty()) {
    {
      const KdTree tree(points.points);
      std::vector<float> nn;
      const size_t step = std::max<size_t>(1, points.size() / 2000);
      for (size_t n = 0; n < points.size(); n += step) nn.push_back(std::sqrt(tree.nearest(points.points[n], int(n)).first));
      std::nth_element(nn.begin(), nn.begin() + nn.size() / 2, nn.end());
      cover_cell = std::max(h, 1.5 * double(nn[nn.size() / 2]));
    }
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
      if (cin >= 0 && cout >= 0 && cin != cout) {
        const Eigen::Vector3i q = (f.foot / cover_cell).array().floor().cast<int>();
        const uint64_t key = (uint64_t(uint32_t(q.x() + (1 << 20))) << 42) ^ (uint64_t(uint32_t(q.y() + (1 << 20))) << 21) ^
                             uint64_t(uint32_t(q.z() + (1 << 20)));
        covered[{std::min(cin, cout), std::max(cin, cout)}].insert(key);
      }
    }
  }
  // Area penalty per pair, less the covered part.
  std::map<std::pair<int, int>, double> penalty, cover_share;
  const double cover_voxels = (cover_cell / h) * (cover_cell / h);
  for (const auto& [pair, area] : shared) {
    double f = 0;
    const auto it = covered.find(pair);
    if (it != covered.end() && area > 0) f = std::min(1.0, o.coverage_gain * double(it->second.size()) * cover_voxels / area);
    penalty[pair] = o.area_weight * area * (1.0 - f);
    cover_share[pair] = f;
  }
  for (Cell& cell : a.cells) cell.neighbours.clear();
  for (const auto& [pair, cost] : penalty) {
    a.cells[pair.first].neighbours.push_back({pair.second, cost});
    a.cells[pair.second].neighbours.push_back({pair.first, cost});
  }

  stage("votes");
  // 6. Minimum cut: source = inside.
  const double w = o.area_weight;
  auto costIn = [&](int c) { return a.cells[c].vote_out + w * a.cells[c].box_area; };
  auto costOut = [&](int c) { return a.cells[c].vote_in; };
  MaxFlow flow(nc + 2);
  const int S = nc, T = nc + 1;
  for (int c = 0; c < nc; ++c) {
    if (costOut(c) > 0) flow.add(S, c, costOut(c), 0);
    if (costIn(c) > 0) flow.add(c, T, costIn(c), 0);
    if (a.cells[c].vote_in + a.cells[c].vote_out == 0) ++result.unlabelled_cells;
  }
  for (const auto& [pair, cost] : penalty)
    if (cost > 0) flow.add(pair.first, pair.second, cost, cost);
  flow.run(S, T);
  const std::vector<bool> side = flow.sourceSide(S);
  std::vector<bool> inside(nc);
  for (int c = 0; c < nc; ++c) inside[c] = side[c];

  // 7. Non-manifold edges: flip the cheapest cell around each.
  {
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
      double d = inside[c] ? costOut(c) - costIn(c) : costIn(c) - costOut(c);
      for (const auto& [n, cost] : a.cells[c].neighbours) d += cost * ((inside[c] == inside[n]) ? 1.0 : -1.0);
      return d;
    };
    bool changed = true;
    while (changed && result.repairs < o.max_repairs) {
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
        ++result.repairs;
        changed = true;
        if (result.repairs >= o.max_repairs) break;
      }
    }
  }
  TopTools_ListOfShape kept;
  for (int c = 0; c < nc; ++c)
    if (inside[c]) kept.Append(a.cells[c].solid), ++result.inside_cells;
  if (result.inside_cells == 0) return finish("no cell of " + std::to_string(nc) + " is inside");

  stage("cut");
  // 8. Merge the inside cells.
  // Fast path: the boundary faces of the inside cells, as oriented in their cell, already
  // share their edges (one arrangement), so their edge-connected groups are closed shells:
  // the outer shell of each component and its cavities (boundarySolid). A non-manifold edge
  // or a shell that fails the check sends the merge to BOPAlgo_CellsBuilder.
  TopoDS_Shape merged;
  std::string shell_problem, shell_repair;
  if (result.inside_cells > 1) {
    std::vector<TopoDS_Shape> faces;
    for (int c = 0; c < nc; ++c) {
      if (!inside[c]) continue;
      for (TopExp_Explorer ex(a.cells[c].solid, TopAbs_FACE); ex.More(); ex.Next()) {
        const int f = a.face_cells.FindIndex(ex.Current()) - 1;
        if (f >= 0 && isBoundaryFace(a, f, inside)) faces.push_back(ex.Current());
      }
    }
    int components = 0;
    const std::optional<TopoDS_Shape> direct = boundarySolid(faces, h, components, shell_problem, shell_repair);
    if (direct) {
      merged = *direct;
      result.construction = "arrangement (boundary shell)";
    }
  }
  if (!merged.IsNull()) {
  } else if (result.inside_cells == 1) {
    merged = kept.First();
  } else {
    result.construction = "arrangement (cells builder)";
    BOPAlgo_CellsBuilder cells;
    cells.SetArguments(kept);
    cells.SetRunParallel(o.parallel);
    try {
      Handle(DeadlineProgress) merge_progress = new DeadlineProgress(deadline);
      cells.Perform(merge_progress->Start());
      if (Clock::now() > deadline)
        return finish("merging " + std::to_string(result.inside_cells) + " cells ran past the " + numberText(o.max_seconds) +
                      " s budget: no solid (boundary shell: " + shell_problem + ")");
      if (cells.HasErrors()) return finish("BOPAlgo_CellsBuilder failed on " + std::to_string(result.inside_cells) + " cells");
      cells.AddAllToResult(1, Standard_False);
      cells.RemoveInternalBoundaries();
      merged = cells.Shape();
    } catch (const Standard_Failure& e) {
      return finish(std::string("BOPAlgo_CellsBuilder raised ") + e.GetMessageString());
    }
  }
  stage("merge");
  // Several solids (a part of several bodies, or inside cells apart from the part): the
  // ones of at least min_component_share of the largest's volume, in one compound.
  std::vector<std::pair<double, TopoDS_Shape>> solids;
  for (TopExp_Explorer ex(merged, TopAbs_SOLID); ex.More(); ex.Next())
    solids.push_back({volumeOf(ex.Current()), ex.Current()});
  std::string note;
  if (!shell_problem.empty()) note += "; boundary shell: " + shell_problem + ", merged by BOPAlgo_CellsBuilder";
  if (!merged.IsNull() && !shell_repair.empty() && shell_problem.empty()) note += "; boundary shell repaired by " + shell_repair;
  if (a.out_of_budget)
    note += "; point classification stopped after " + std::to_string(a.classifications) + " points tested (some votes lost)";
  if (solids.empty()) {
    result.shape = merged;
    return finish("merging " + std::to_string(result.inside_cells) + " inside cells gave no solid");
  }
  // The merge must keep the inside cells' volume: a solid turned inside out by the booleans
  // (negative volume) or cells lost in the merge would otherwise pass as a smaller valid solid.
  {
    double merged_volume = 0, cells_volume = 0;
    for (const auto& [volume, shape] : solids) merged_volume += volume;
    for (int c = 0; c < nc; ++c)
      if (inside[c]) cells_volume += a.cells[c].volume;
    if (std::abs(merged_volume - cells_volume) > 0.01 * cells_volume) {
      TopoDS_Compound shells;  // never handed out as solids
      builder.MakeCompound(shells);
      for (TopExp_Explorer ex(merged, TopAbs_SHELL); ex.More(); ex.Next()) builder.Add(shells, ex.Current());
      result.shape = shells;
      return finish("the merged cells are not a valid solid: their volume " + numberText(merged_volume) +
                    " is not the inside cells' " + numberText(cells_volume) + note);
    }
  }
  std::stable_sort(solids.begin(), solids.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  TopoDS_Shape solid = solids[0].second;
  {
    TopoDS_Compound several;
    builder.MakeCompound(several);
    int kept_solids = 0, dropped = 0;
    double dropped_volume = 0;
    // A second body has to be where the input points are: a share of its boundary (by area)
    // covered by them, the way faces are covered in the labelling. Inside cells apart from the
    // part (the tube of a fillet's full torus, a pocket between extended planes) are not.
    auto coverage = [&](const TopoDS_Shape& body) {
      double area = 0, covered_area = 0;
      for (TopExp_Explorer ex(body, TopAbs_FACE); ex.More(); ex.Next()) {
        const double fa = areaOf(ex.Current());
        area += fa;
        const int f = a.face_cells.FindIndex(ex.Current());
        if (f == 0) continue;  // not an arrangement face (one a STEP round trip rebuilt): uncovered
        std::vector<int> cs;
        for (TopTools_ListIteratorOfListOfShape it(a.face_cells(f)); it.More(); it.Next()) cs.push_back(a.cell_map.FindIndex(it.Value()) - 1);
        if (cs.size() < 2) continue;
        const auto it = cover_share.find({std::min(cs[0], cs[1]), std::max(cs[0], cs[1])});
        if (it != cover_share.end()) covered_area += fa * it->second;
      }
      return area > 0 ? covered_area / area : 0.0;
    };
    double dropped_coverage = 0;
    for (size_t i = 0; i < solids.size(); ++i) {
      const auto& [volume, shape] = solids[i];
      const double covered = i == 0 ? 1.0 : coverage(shape);
      if (i == 0 || (volume >= o.min_component_share * solids[0].first && covered >= o.min_component_coverage))
        builder.Add(several, shape), ++kept_solids;
      else ++dropped, dropped_volume += volume, dropped_coverage = std::max(dropped_coverage, covered);
    }
    if (kept_solids > 1) solid = several;
    result.solids = kept_solids;
    if (dropped > 0)
      note += "; dropped " + std::to_string(dropped) + " separate solids too small or not covered by the input (volume " +
              numberText(dropped_volume) + ", at most " + numberText(100.0 * dropped_coverage) + " % of a boundary covered)";
  }
  std::string repaired;
  SolidCheck check = checkRepaired(solid, h, &repaired);
  if (!repaired.empty()) note += "; repaired by " + repaired;

  // 9. Unify faces of one surface; kept only when it still checks with the same volume. First
  // surface by surface, which stalls only on the groups that stall alone; then over the whole
  // solid, which also joins split edges, unless a group stalled (the whole solid stalls on it
  // too: the shipped flange spent its 10 s there and merged nothing).
  bool group_stalled = false;
  if (o.unify && check.valid) {
    std::string why;
    const std::optional<SurfaceUnifyResult> grouped =
        unifyFacesPerSurface(solid, o.max_unify_group_seconds, o.max_unify_seconds, why);
    group_stalled = !grouped || grouped->left_out > 0;
    if (!grouped) {
      note += "; merging the faces of each surface failed (" + why + ")";
    } else if (grouped->merged > 0) {
      const SolidCheck gc = checkSolid(grouped->shape);
      const double change = std::abs(gc.volume - check.volume) / std::max(1e-12, std::abs(check.volume));
      if (gc.valid && change <= 1e-3) {
        solid = grouped->shape;
        check = gc;
        result.merged_surfaces = grouped->merged;
        note += "; merged the faces of " + std::to_string(grouped->merged) + " of " + std::to_string(grouped->groups) +
                " split surfaces (" + std::to_string(grouped->faces_before) + " -> " +
                std::to_string(grouped->faces_after) + " faces)";
      } else {
        note += "; the faces merged surface by surface failed the check (" +
                (gc.valid ? "volume changed by " + numberText(100 * change) + " %" : gc.problem) + ")";
      }
    }
    if (grouped && grouped->left_out > 0)
      note += "; " + std::to_string(grouped->left_out) + " surfaces' faces not merged (OCC stalled on them)";
  }
  if (o.unify && check.valid && group_stalled) {
    note += "; UnifySameDomain over the whole solid skipped (it stalls where a surface's faces did)";
  } else if (o.unify && check.valid && check.faces > o.max_unify_faces) {
    note += "; UnifySameDomain skipped (" + std::to_string(check.faces) + " faces > " +
            std::to_string(o.max_unify_faces) + "), kept the split faces";
  } else if (o.unify && check.valid) {
    // One attempt on the solid as built; when that fails, one on its STEP round trip.
    auto unifyChecked = [&](bool via_step, std::string& why) -> std::optional<std::pair<TopoDS_Shape, SolidCheck>> {
      const std::optional<TopoDS_Shape> unified = unifyFacesWithTimeLimit(solid, o.max_unify_seconds, why, via_step);
      if (!unified) {
        why = " " + why;
        return std::nullopt;
      }
      try {
        SolidCheck uc = checkSolid(*unified);
        const double change = std::abs(uc.volume - check.volume) / std::max(1e-12, std::abs(check.volume));
        // A thousandth of the volume: far below the surfaces' own accuracy (a tenth of a voxel
        // over the part's area is about 1 %), far above nothing; a unify gone wrong changes far
        // more (0.011 % and 0.012 % were measured on valid unified results refused at 1e-4).
        if (uc.valid && change <= 1e-3) return std::make_pair(*unified, uc);
        why = "'s result failed the check (" + (uc.valid ? "volume changed by " + numberText(100 * change) + " %" : uc.problem) + ")";
      } catch (const Standard_Failure&) {
        why = " raised";
      }
      return std::nullopt;
    };
    std::string why, step_why;
    auto unified = unifyChecked(false, why);
    if (!unified) {
      unified = unifyChecked(true, step_why);
      if (unified) note += "; UnifySameDomain" + why + ", unified after a STEP round trip";
    }
    if (unified) {
      solid = unified->first;
      check = unified->second;
      result.unified = true;
    } else {
      note += "; UnifySameDomain" + why + " (after a STEP round trip:" + step_why + "), kept the split faces";
    }
  }
  stage("unify");
  // A single solid shape, not a compound around it.
  TopExp_Explorer first(solid, TopAbs_SOLID);
  if (first.More() && check.solids == 1) solid = first.Current();
  result.shape = solid;
  result.is_solid = check.solids >= 1;
  result.closed = check.closed;
  result.valid = check.valid;
  result.volume = check.volume;
  result.faces = check.faces;
  result.edges = check.edges;
  result.vertices = check.vertices;
  if (result.repairs > 0) note += "; flipped " + std::to_string(result.repairs) + " cells at non-manifold edges";

  // Surface of every face: the nearest input surface at a point inside it (-1: the box).
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  Handle(IntTools_Context) context = new IntTools_Context();
  for (int f = 1; f <= faces.Extent(); ++f) {
    gp_Pnt P;
    gp_Pnt2d uv;
    int best = -1;
    try {
      if (BOPTools_AlgoTools3D::PointInFace(TopoDS::Face(faces(f)), P, uv, context) == 0) {
        double best_d = 1e-5;
        for (size_t s = 0; s < surfaces.size(); ++s) {
          const double d = surfaceDistance(surfaces[s], vec(P));
          if (d < best_d) best_d = d, best = surface_index[s];
        }
      }
    } catch (const Standard_Failure&) {
    }
    result.face_surfaces.push_back(best);
  }
  for (int s : result.face_surfaces)
    if (s < 0) {
      result.reaches_box = true;
      note += "; the solid touches the padded box (a surface is missing)";
      break;
    }
  if (!check.valid) {
    // Never hand out an invalid solid as a solid: its shells, in a compound.
    TopoDS_Compound shells;
    builder.MakeCompound(shells);
    for (TopExp_Explorer ex(solid, TopAbs_SHELL); ex.More(); ex.Next()) builder.Add(shells, ex.Current());
    result.shape = shells;
    result.is_solid = false;
    result.volume = 0;
    return finish("the merged cells are not a valid solid: " + check.problem + note);
  }
  return finish("ok" + note);
}

SolidResult buildSolidRetried(const std::vector<Surface>& input, const Grid3<int8_t>& occupancy, const PointCloud& points,
                              const SolidOptions& o, const std::vector<std::vector<Vec3d>>& supports) {
  SolidResult first = buildSolidOnce(input, occupancy, points, o, supports);
  if (first.valid || !o.local_faces || supports.empty() || first.seconds > o.max_retry_seconds) return first;
  // Faces bounded to supports that stop short (a part thinner than the margin, a support
  // that misses a face's far end) can leave nothing enclosed: the whole surfaces again.
  SolidOptions whole = o;
  whole.local_faces = false;
  SolidResult second = buildSolidOnce(input, occupancy, points, whole, supports);
  // The general fuse fails on near-coincident geometry (surfaces a hair apart): a fuzzy
  // tolerance of a fiftieth of a voxel lets it merge them.
  if (!second.valid && o.fuzzy <= 0 && second.status.rfind("BOPAlgo_MakerVolume failed", 0) == 0 &&
      first.seconds + second.seconds <= o.max_retry_seconds + o.max_seconds) {
    whole.fuzzy = 0.02 * gridSpacing(occupancy.resolution);
    SolidResult fuzzy = buildSolidOnce(input, occupancy, points, whole, supports);
    fuzzy.seconds += second.seconds;
    if (fuzzy.valid) fuzzy.status += "; with a fuzzy tolerance of " + numberText(whole.fuzzy);
    second = fuzzy;
  }
  second.seconds += first.seconds;
  if (!second.valid) {
    first.seconds = second.seconds;
    first.status += "; with whole faces too: " + second.status;
    return first;
  }
  second.status += "; whole faces (faces bounded to their supports gave: " + first.status + ")";
  return second;
}

// points_on_faces of `input_points`, timed as a stage of the solid.
void measurePointsOnFaces(SolidResult& solid, const std::vector<Vec3f>& input_points, double within) {
  if (within <= 0 || solid.faces == 0 || input_points.empty()) return;
  const auto t0 = Clock::now();
  solid.points_on_faces = shareOfPointsOnFaces(solid.shape, input_points, within);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  solid.stage_seconds.push_back({"points on faces", seconds});
  solid.seconds += seconds;
}

}  // namespace

SolidResult buildSolid(const std::vector<Surface>& input, const Grid3<int8_t>& occupancy, const PointCloud& points,
                       const SolidOptions& o, const std::vector<std::vector<Vec3d>>& supports,
                       const std::vector<Vec3f>& input_points) {
  SolidResult solid = buildSolidRetried(input, occupancy, points, o, supports);
  measurePointsOnFaces(solid, input_points, o.points_within);
  // A valid solid can still be wrong: a support that stops short (a face the cells split, an
  // axis snapped a little) can leave a gap the labelling closes wrongly, and then few input
  // points lie on its faces. The whole faces are the slower second try, under the same bound
  // on retries as for an invalid solid.
  if (solid.valid && !solid.whole_faces && solid.points_on_faces >= 0 && solid.points_on_faces < o.min_points_on_faces &&
      solid.seconds <= o.max_retry_seconds) {
    SolidOptions whole = o;
    whole.local_faces = false;
    SolidResult second = buildSolidOnce(input, occupancy, points, whole, supports);
    measurePointsOnFaces(second, input_points, o.points_within);
    const double seconds = solid.seconds + second.seconds;
    if (second.valid && second.points_on_faces > solid.points_on_faces + 0.05) {
      second.status += "; whole faces (" + percentText(solid.points_on_faces) +
                       " of the points on the faces bounded to their supports)";
      solid = std::move(second);
    } else {
      solid.status += "; whole faces did no better";
    }
    solid.seconds = seconds;
  }
  if (solid.valid && solid.points_on_faces >= 0 && solid.points_on_faces < o.min_points_on_faces)
    solid.status += "; only " + percentText(solid.points_on_faces) +
                    " of the input points lie on its faces (a surface is missing, or cells were labelled wrongly)";
  return solid;
}

}  // namespace nvd::fit
