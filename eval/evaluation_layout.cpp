#include "eval/evaluation_layout.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/ply.h"

namespace fs = std::filesystem;

namespace nvd::eval {

namespace {

const char* const kLayoutFiles[] = {"vertices.ply", "curves.ply", "surfaces.ply", "adj_matrix.txt"};

void sortUnique(IndexPairs& pairs) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

int parseIndex(const std::string& token, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(token.c_str(), &end, 10);
  if (token.empty() || *end != '\0' || errno == ERANGE || value > INT_MAX || value < INT_MIN)
    throw Error(where + ": '" + token + "' is not an integer index");
  if (value < 0) throw Error(where + ": negative index " + token);
  return int(value);
}

bool hasAnyLayoutFile(const fs::path& dir) {
  std::error_code ec;
  for (const char* name : kLayoutFiles)
    if (fs::is_regular_file(dir / name, ec)) return true;
  return false;
}

// NaN or inf coordinates would break the kd-tree ordering and every mean.
void requireFiniteCoordinates(const std::vector<Vec3f>& points, const std::string& source) {
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite()) throw Error(source + ": point " + std::to_string(i) + " has a non-finite coordinate");
}

}  // namespace

Adjacency parseAdjacencyMatrix(const std::string& text, const std::string& source) {
  Adjacency adjacency;
  enum class Section { kNone, kFe, kEv } section = Section::kNone;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream tokens(line);
    std::vector<std::string> words;
    for (std::string w; tokens >> w;) words.push_back(w);
    if (words.empty()) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    if (words.size() == 1 && words[0] == "FE") {
      if (section != Section::kNone) throw Error(where + ": repeated FE header");
      section = Section::kFe;
      continue;
    }
    if (words.size() == 1 && words[0] == "EV") {
      if (section != Section::kFe) throw Error(where + ": EV header before FE");
      section = Section::kEv;
      continue;
    }
    if (section == Section::kNone) throw Error(where + ": expected the FE header, got '" + words[0] + "'");
    const int owner = parseIndex(words[0], where);
    for (size_t k = 1; k < words.size(); ++k) {
      const int other = parseIndex(words[k], where);
      (section == Section::kFe ? adjacency.fe : adjacency.ev).emplace_back(owner, other);
    }
  }
  if (section == Section::kNone) throw Error(source + ": missing FE header");
  if (section == Section::kFe) throw Error(source + ": missing EV header");
  sortUnique(adjacency.fe);
  sortUnique(adjacency.ev);
  return adjacency;
}

std::string formatAdjacencyMatrix(const EvaluationLayout& layout) {
  std::vector<std::vector<int>> curves_of_surface(layout.surfaces.size());
  std::vector<std::vector<int>> vertices_of_curve(layout.curves.size());
  for (auto [s, c] : layout.fe) {
    if (s >= int(curves_of_surface.size())) curves_of_surface.resize(s + 1);
    curves_of_surface[s].push_back(c);
  }
  for (auto [c, v] : layout.ev) {
    if (c >= int(vertices_of_curve.size())) vertices_of_curve.resize(c + 1);
    vertices_of_curve[c].push_back(v);
  }
  std::ostringstream out;
  out << "FE\n";
  for (size_t s = 0; s < curves_of_surface.size(); ++s) {
    out << s;
    for (int c : curves_of_surface[s]) out << ' ' << c;
    out << '\n';
  }
  out << "EV\n";
  for (size_t c = 0; c < vertices_of_curve.size(); ++c) {
    out << c;
    for (int v : vertices_of_curve[c]) out << ' ' << v;
    out << '\n';
  }
  return out.str();
}

PointGroups groupByPrimitiveIndex(const std::vector<Vec3f>& points, const std::vector<int>* primitive_index,
                                  const std::string& source) {
  if (points.empty()) return {};
  if (primitive_index == nullptr || primitive_index->empty())
    throw Error(source + ": no int property primitive_index");
  if (primitive_index->size() != points.size())
    throw Error(source + ": primitive_index has " + std::to_string(primitive_index->size()) + " values for " +
                std::to_string(points.size()) + " points");
  int largest = -1;
  for (size_t i = 0; i < points.size(); ++i) {
    const int id = (*primitive_index)[i];
    if (id < 0)
      throw Error(source + ": primitive_index " + std::to_string(id) + " of point " + std::to_string(i) +
                  " is negative");
    largest = std::max(largest, id);
  }
  PointGroups groups(size_t(largest) + 1);
  for (size_t i = 0; i < points.size(); ++i) groups[(*primitive_index)[i]].push_back(points[i]);
  return groups;
}

std::optional<std::string> findLayoutDirectory(const std::string& dir) {
  const fs::path root(dir);
  if (hasAnyLayoutFile(root)) return root.string();
  if (hasAnyLayoutFile(root / "eval")) return (root / "eval").string();
  return std::nullopt;
}

EvaluationLayout readEvaluationLayout(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": no such directory");
  const std::optional<std::string> found = findLayoutDirectory(dir);
  if (!found)
    throw Error(dir + ": no evaluation layout (vertices.ply, curves.ply, surfaces.ply, adj_matrix.txt) here or in eval/");
  const fs::path root(*found);
  for (const char* name : kLayoutFiles)
    if (!fs::is_regular_file(root / name, ec)) throw Error((root / name).string() + ": missing");

  EvaluationLayout layout;
  layout.vertices = io::readPlyPoints((root / "vertices.ply").string()).points;
  requireFiniteCoordinates(layout.vertices, (root / "vertices.ply").string());
  for (const char* name : {"curves.ply", "surfaces.ply"}) {
    const std::string path = (root / name).string();
    const io::PlyPoints ply = io::readPlyPoints(path);
    requireFiniteCoordinates(ply.points, path);
    const auto it = ply.int_props.find("primitive_index");
    PointGroups groups = groupByPrimitiveIndex(ply.points, it == ply.int_props.end() ? nullptr : &it->second, path);
    (std::string(name) == "curves.ply" ? layout.curves : layout.surfaces) = std::move(groups);
  }
  const std::string adjacency_path = (root / "adj_matrix.txt").string();
  std::ifstream in(adjacency_path, std::ios::binary);
  if (!in) throw Error(adjacency_path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  Adjacency adjacency = parseAdjacencyMatrix(text.str(), adjacency_path);
  layout.fe = std::move(adjacency.fe);
  layout.ev = std::move(adjacency.ev);
  return layout;
}

void writeEvaluationLayout(const std::string& dir, const EvaluationLayout& layout) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create directory (" + ec.message() + ")");
  const fs::path root(dir);

  io::PlyPoints vertices;
  vertices.points = layout.vertices;
  auto& vertex_ids = vertices.int_props["primitive_index"];
  for (size_t v = 0; v < layout.vertices.size(); ++v) vertex_ids.push_back(int(v));
  io::writePlyPoints((root / "vertices.ply").string(), vertices);

  for (const auto& [name, groups] : {std::pair<const char*, const PointGroups*>{"curves.ply", &layout.curves},
                                     std::pair<const char*, const PointGroups*>{"surfaces.ply", &layout.surfaces}}) {
    io::PlyPoints ply;
    auto& ids = ply.int_props["primitive_index"];
    for (size_t g = 0; g < groups->size(); ++g)
      for (const Vec3f& p : (*groups)[g]) {
        ply.points.push_back(p);
        ids.push_back(int(g));
      }
    io::writePlyPoints((root / name).string(), ply);
  }

  const std::string adjacency_path = (root / "adj_matrix.txt").string();
  std::ofstream out(adjacency_path, std::ios::binary);
  out << formatAdjacencyMatrix(layout);
  if (!out) throw Error(adjacency_path + ": cannot write");
}

EvaluationLayout removeEmptyPrimitives(const EvaluationLayout& layout) {
  auto compact = [](const PointGroups& groups, PointGroups& kept) {
    std::vector<int> new_index(groups.size(), -1);
    for (size_t g = 0; g < groups.size(); ++g)
      if (!groups[g].empty()) {
        new_index[g] = int(kept.size());
        kept.push_back(groups[g]);
      }
    return new_index;
  };
  EvaluationLayout out;
  out.vertices = layout.vertices;
  const std::vector<int> curve_index = compact(layout.curves, out.curves);
  const std::vector<int> surface_index = compact(layout.surfaces, out.surfaces);
  auto lookup = [](const std::vector<int>& map, int i) { return i < int(map.size()) ? map[i] : -1; };
  for (auto [s, c] : layout.fe) {
    const int s2 = lookup(surface_index, s), c2 = lookup(curve_index, c);
    if (s2 >= 0 && c2 >= 0) out.fe.emplace_back(s2, c2);
  }
  for (auto [c, v] : layout.ev) {
    const int c2 = lookup(curve_index, c);
    if (c2 >= 0 && v < int(layout.vertices.size())) out.ev.emplace_back(c2, v);
  }
  sortUnique(out.fe);
  sortUnique(out.ev);
  return out;
}

size_t pointCount(const PointGroups& groups) {
  size_t n = 0;
  for (const auto& g : groups) n += g.size();
  return n;
}

std::vector<Vec3f> pooledPoints(const PointGroups& groups) {
  std::vector<Vec3f> all;
  all.reserve(pointCount(groups));
  for (const auto& g : groups) all.insert(all.end(), g.begin(), g.end());
  return all;
}

}  // namespace nvd::eval
