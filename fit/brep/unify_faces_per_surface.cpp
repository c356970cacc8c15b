#include "fit/brep/unify_faces_per_surface.h"

#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_Surface.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <vector>

#include "fit/brep/shape_job_in_child.h"
#include "fit/brep/shape_measures.h"

namespace nvd::fit {

namespace {

// A group's merged faces must keep its area within this share: more means UnifySameDomain
// dropped or doubled a piece.
constexpr double kMaxMergedAreaChange = 1e-4;

// Outcome bytes of one group, as the child reports them.
constexpr char kMerged = 'm', kKept = 'k', kRefused = 'r', kSkipped = 's';

struct FaceGroup {
  const Geom_Surface* surface = nullptr;
  TopLoc_Location location;
  std::vector<TopoDS_Face> faces;
};

struct ShellGroups {
  TopoDS_Shape shell;
  std::vector<FaceGroup> groups;  // in order of first face
};

struct SolidGroups {
  TopoDS_Shape solid;
  std::vector<ShellGroups> shells;
};

std::vector<SolidGroups> groupFaces(const TopoDS_Shape& shape) {
  std::vector<SolidGroups> solids;
  for (TopExp_Explorer b(shape, TopAbs_SOLID); b.More(); b.Next()) {
    SolidGroups& body = solids.emplace_back();
    body.solid = b.Current();
    std::vector<ShellGroups>& shells = body.shells;
    for (TopExp_Explorer s(b.Current(), TopAbs_SHELL); s.More(); s.Next()) {
      ShellGroups& sg = shells.emplace_back();
      sg.shell = s.Current();
      for (TopExp_Explorer f(s.Current(), TopAbs_FACE); f.More(); f.Next()) {
        const TopoDS_Face face = TopoDS::Face(f.Current());
        TopLoc_Location location;
        const Geom_Surface* surface = BRep_Tool::Surface(face, location).get();
        auto it = std::find_if(sg.groups.begin(), sg.groups.end(), [&](const FaceGroup& g) {
          return g.surface == surface && g.location.IsEqual(location);
        });
        if (it == sg.groups.end()) it = sg.groups.insert(sg.groups.end(), FaceGroup{surface, location, {}});
        it->faces.push_back(face);
      }
    }
  }
  return solids;
}

// The merged faces of one group, or nullopt (kept as they are) with the outcome byte.
std::optional<TopoDS_Shape> mergeGroup(const FaceGroup& group, char& outcome) {
  BRep_Builder builder;
  TopoDS_Shell shell;
  builder.MakeShell(shell);
  for (const TopoDS_Face& f : group.faces) builder.Add(shell, f);
  try {
    ShapeUpgrade_UnifySameDomain unify(shell, Standard_False, Standard_True, Standard_False);
    unify.Build();
    const TopoDS_Shape merged = unify.Shape();
    const int faces = countOf(merged, TopAbs_FACE);
    if (faces == 0 || faces >= int(group.faces.size())) return outcome = kKept, std::nullopt;
    const double before = areaOf(shell), after = areaOf(merged);
    if (!(std::abs(after - before) <= kMaxMergedAreaChange * before)) return outcome = kRefused, std::nullopt;
    return outcome = kMerged, merged;
  } catch (const Standard_Failure&) {
    return outcome = kRefused, std::nullopt;
  }
}

// Every solid's shells rebuilt with their groups merged, except the candidates (groups of two
// or more faces, numbered in order over all shells) in `skip`; one unit_done byte per
// candidate. One solid comes back as a solid, several (a part of several bodies) as a compound.
TopoDS_Shape mergeAll(const std::vector<SolidGroups>& solids, const std::set<int>& skip,
                      const std::function<void(char)>& unit_done) {
  BRep_Builder builder;
  TopoDS_Compound bodies;
  builder.MakeCompound(bodies);
  int candidate = 0;
  for (const SolidGroups& body : solids) {
    TopoDS_Solid out;
    builder.MakeSolid(out);
    for (const ShellGroups& sg : body.shells) {
      TopoDS_Shell shell;
      builder.MakeShell(shell);
      for (const FaceGroup& g : sg.groups) {
        std::optional<TopoDS_Shape> merged;
        if (g.faces.size() >= 2) {
          char outcome = kSkipped;
          if (!skip.count(candidate)) merged = mergeGroup(g, outcome);
          unit_done(outcome);
          ++candidate;
        }
        if (merged)
          for (TopExp_Explorer f(*merged, TopAbs_FACE); f.More(); f.Next()) builder.Add(shell, f.Current());
        else
          for (const TopoDS_Face& f : g.faces) builder.Add(shell, f);
      }
      shell.Closed(sg.shell.Closed());
      shell.Orientation(sg.shell.Orientation());
      builder.Add(out, shell);
    }
    out.Orientation(body.solid.Orientation());
    if (solids.size() == 1) return out;
    builder.Add(bodies, out);
  }
  return bodies;
}

}  // namespace

std::optional<SurfaceUnifyResult> unifyFacesPerSurface(const TopoDS_Shape& solid, double group_seconds,
                                                       double total_seconds, std::string& why) {
  const std::vector<SolidGroups> solids = groupFaces(solid);
  SurfaceUnifyResult result;
  result.faces_before = countOf(solid, TopAbs_FACE);
  if (solids.empty()) return why = "no solid to merge", std::nullopt;
  for (const SolidGroups& body : solids)
    for (const ShellGroups& sg : body.shells)
      for (const FaceGroup& g : sg.groups) result.groups += g.faces.size() >= 2 ? 1 : 0;
  std::set<int> left_out;
  double left = total_seconds;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    const ShapeJobResult r = runShapeJobInChild(
        [&](const std::function<void(char)>& unit_done) -> std::optional<TopoDS_Shape> {
          return mergeAll(solids, left_out, unit_done);
        },
        group_seconds, left);
    left -= std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.shape) {
      result.shape = *r.shape;
      result.left_out = int(left_out.size());
      result.merged = int(std::count(r.units.begin(), r.units.end(), kMerged));
      result.refused = int(std::count(r.units.begin(), r.units.end(), kRefused));
      result.faces_after = countOf(result.shape, TopAbs_FACE);
      return result;
    }
    // The group the child was working on when it stopped is left out, and the child restarted.
    const int at = int(r.units.size());
    if (at >= result.groups || left <= 0 || left_out.count(at)) {
      why = r.why;
      return std::nullopt;
    }
    left_out.insert(at);
  }
}

}  // namespace nvd::fit
