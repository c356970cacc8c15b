#include "fit/brep/boundary_solid.h"

#include <BRepClass3d_SolidClassifier.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <map>
#include <unordered_map>

#include "fit/brep/shape_measures.h"
#include "fit/brep/solid_check.h"

namespace nvd::fit {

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

}  // namespace nvd::fit
