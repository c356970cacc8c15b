#include "fit/output/model_json.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "fit/cells/fit_cell.h"
#include "fit/cells/grow_surfaces.h"

namespace nvd::fit {

namespace {

// The keys readFinishedModel reads back: one spelling for the writer and the reader.
constexpr const char* kInputKey = "input";
constexpr const char* kCountsKey = "counts";
constexpr const char* kSurfacesKey = "surfaces";
constexpr const char* kCurvesKey = "curves";
constexpr const char* kVerticesKey = "vertices";
constexpr const char* kBrepKey = "brep";
constexpr const char* kValidKey = "valid";
constexpr const char* kVolumeKey = "volume";
constexpr const char* kFinishedKey = "finished";

nlohmann::json vec(const Vec3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json surfaceJson(const ReconstructedSurface& rs, const CanonicalFrame& f) {
  const Surface& s = rs.surface;
  nlohmann::json j{{"type", surfaceTypeName(s.type)}};
  const Vec3d L = f.toUser(s.location);
  switch (s.type) {
    case SurfaceType::Plane: j["point"] = vec(L); j["normal"] = vec(s.axis); break;
    case SurfaceType::Cylinder: j["axis_point"] = vec(L); j["axis"] = vec(s.axis); j["radius"] = f.lengthToUser(s.radius); break;
    case SurfaceType::Cone: j["apex"] = vec(L); j["axis"] = vec(s.axis); j["semi_angle"] = s.semi_angle; break;
    case SurfaceType::Sphere: j["center"] = vec(L); j["radius"] = f.lengthToUser(s.radius); break;
    case SurfaceType::Torus:
      j["center"] = vec(L);
      j["axis"] = vec(s.axis);
      j["major_radius"] = f.lengthToUser(s.radius);
      j["minor_radius"] = f.lengthToUser(s.minor_radius);
      break;
    case SurfaceType::Other: break;
  }
  j["x_direction"] = vec(s.x_direction);
  j["fit_error"] = f.lengthToUser(rs.error);
  j["support_nodes"] = rs.nodes.size();
  j["cells"] = rs.cells;
  j["from_residue"] = rs.from_residue;
  j["from_completion"] = rs.from_completion;
  return j;
}

nlohmann::json curveJson(const ReconstructedCurve& rc, const CanonicalFrame& f) {
  const Curve& c = rc.curve;
  nlohmann::json j{{"type", curveTypeName(c.type)}};
  switch (c.type) {
    case CurveType::Line:
      j["point"] = vec(f.toUser(c.location));
      j["direction"] = vec(c.direction);
      j["first"] = f.lengthToUser(c.first);
      j["last"] = f.lengthToUser(c.last);
      break;
    case CurveType::Circle:
    case CurveType::Ellipse:
      j["center"] = vec(f.toUser(c.location));
      j["normal"] = vec(c.direction);
      j["x_direction"] = vec(c.x_direction);
      j[c.type == CurveType::Circle ? "radius" : "major_radius"] = f.lengthToUser(c.radius);
      if (c.type == CurveType::Ellipse) j["minor_radius"] = f.lengthToUser(c.minor_radius);
      j["first"] = c.first;
      j["last"] = c.last;
      break;
    case CurveType::Other: {
      auto& pts = j["polyline"] = nlohmann::json::array();
      for (const auto& p : c.samples) pts.push_back(vec(f.toUser(p)));
      break;
    }
  }
  j["closed"] = c.closed();
  j["length"] = f.lengthToUser(curveLength(c));
  j["source"] = curveSourceName(rc.source);
  j["fit_error"] = f.lengthToUser(rc.error);
  j["inliers"] = rc.inliers;
  j["surfaces"] = rc.surfaces;
  j["vertices"] = rc.vertices;
  return j;
}

}  // namespace

nlohmann::json reconstructionJson(const Reconstruction& r, const ReconstructionInfo& info, const SolidResult* solid) {
  const CanonicalFrame& f = info.frame;
  nlohmann::json j;
  j[kInputKey] = info.input;
  j["input_kind"] = info.input_kind;
  if (!info.device.empty()) j["device"] = {{"name", info.device}, {"memory_peak_bytes", info.device_memory_peak}};
  j["boundary"] = info.boundary;
  if (!info.boundary_candidates.empty()) {
    nlohmann::json candidates = nlohmann::json::array();
    for (const auto& c : info.boundary_candidates)
      candidates.push_back({{"boundary", c.boundary},
                            {"fit_error", info.frame.lengthToUser(c.fit_error)},
                            {"surfaces", c.surfaces},
                            {"kept", c.boundary == info.boundary}});
    j["boundary_candidates"] = candidates;
  }
  j["frame"] = {{"center", vec(f.center)}, {"scale", f.scale}, {"source", info.frame_source},
                {"rule", "canonical = (user - center) * scale; every value here is in user units"}};
  j["normals"] = {{"source", info.normals}};
  if (info.normals == "estimated") {
    const normals::NormalEstimate& e = info.normal_estimate;
    j["normals"].update({{"neighbours", e.neighbours},
                         {"spacing", f.lengthToUser(e.spacing)},
                         {"oriented_by_outside", e.oriented_by_outside},
                         {"oriented_by_wall", e.oriented_by_wall},
                         {"oriented_by_neighbours", e.oriented_by_neighbours},
                         {"encloses_volume", e.encloses_volume},
                         {"seconds", e.seconds}});
  }
  const normals::DenoiseReport& d = info.denoise;
  j["denoise"] = {{"applied", d.applied}, {"noise_before", f.lengthToUser(d.noise_before)}};
  if (d.applied)
    j["denoise"].update({{"noise_after", f.lengthToUser(d.noise_after)},
                         {"neighbours", d.neighbours},
                         {"moved_points", d.moved},
                         {"median_shift", f.lengthToUser(d.median_shift)},
                         {"seconds", d.seconds}});
  if (info.completion.ran) {
    const CompletionReport& c = info.completion;
    auto clusters = nlohmann::json::array();
    for (const auto& cluster : c.unexplained)
      clusters.push_back({{"points", cluster.points.size()}, {"centre", vec(f.toUser(cluster.centre))}});
    j["completion"] = {{"added_surfaces", c.added_surfaces}, {"rounds", c.rounds}, {"tried_rounds", c.tried_rounds},
                       {"seconds", c.seconds}, {"unexplained_clusters", clusters}};
  }
  j["noise_estimate"] = f.lengthToUser(r.noise);
  j["seed"] = info.seed;
  j["cells"] = {{"total", r.cells},          {"surface", r.surface_cells}, {"curve", r.curve_cells},
                {"vertex", r.vertex_cells},  {"unfit", r.unfit_cells},     {"ransac_split", r.ransac_cells}};
  j["merged_surfaces"] = r.merged_surfaces;
  j["absorbed_fragments"] = r.absorbed_fragments;
  j["residue_surfaces"] = r.residue_surfaces;
  j["residue_points"] = r.residue_points;
  j["simpler_types"] = r.simpler_types;
  j["snapped_axes"] = r.snapped_axes;
  std::vector<std::vector<int>> fe(r.surfaces.size()), fv(r.surfaces.size());
  for (size_t c = 0; c < r.curves.size(); ++c)
    for (int s : r.curves[c].surfaces) fe[s].push_back(int(c));
  for (size_t v = 0; v < r.vertices.size(); ++v)
    for (int s : r.vertices[v].surfaces) fv[s].push_back(int(v));
  auto& surfaces = j["surfaces"] = nlohmann::json::array();
  for (size_t s = 0; s < r.surfaces.size(); ++s) {
    nlohmann::json sj = surfaceJson(r.surfaces[s], f);
    sj["index"] = s;
    sj["curves"] = fe[s];
    sj["vertices"] = fv[s];
    surfaces.push_back(std::move(sj));
  }
  auto& curves = j["curves"] = nlohmann::json::array();
  for (size_t c = 0; c < r.curves.size(); ++c) {
    nlohmann::json cj = curveJson(r.curves[c], f);
    cj["index"] = c;
    curves.push_back(std::move(cj));
  }
  auto& vertices = j["vertices"] = nlohmann::json::array();
  for (size_t v = 0; v < r.vertices.size(); ++v)
    vertices.push_back({{"index", v},
                        {"position", vec(f.toUser(r.vertices[v].position))},
                        {"curves", r.vertices[v].curves},
                        {"surfaces", r.vertices[v].surfaces}});
  auto& ff = j["ff"] = nlohmann::json::array();
  for (const auto& [a, b] : r.ff) ff.push_back({a, b});
  size_t fe_count = 0, ev_count = 0;
  for (const auto& c : r.curves) fe_count += c.surfaces.size(), ev_count += c.vertices.size();
  j[kCountsKey] = {{kSurfacesKey, r.surfaces.size()}, {kCurvesKey, r.curves.size()}, {kVerticesKey, r.vertices.size()},
                 {"ff", r.ff.size()},             {"fe", fe_count},          {"ev", ev_count}};
  auto& times = j["times"] = nlohmann::json::array();
  for (const auto& t : info.times) times.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
  for (const auto& t : r.times) times.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
  if (solid) {
    const double scale3 = f.scale * f.scale * f.scale;
    j[kBrepKey] = {{kValidKey, solid->valid},
                 {"closed", solid->closed},
                 {"is_solid", solid->is_solid},
                 {"solids", solid->solids},
                 {"reaches_box", solid->reaches_box},
                 {kVolumeKey, solid->volume / scale3},
                 {"points_on_faces", solid->points_on_faces},
                 {"faces", solid->faces},
                 {"edges", solid->edges},
                 {"vertices", solid->vertices},
                 {"construction", solid->construction},
                 {"whole_faces", solid->whole_faces},
                 {"cells", solid->cells},
                 {"inside_cells", solid->inside_cells},
                 {"snapped_surfaces", solid->snapped},
                 {"unified", solid->unified},
                 {"merged_surfaces", solid->merged_surfaces},
                 {"status", solid->status},
                 {"seconds", solid->seconds}};
    // Where the solid's seconds went (a retry's stages follow the first try's).
    auto& steps = j[kBrepKey]["stage_seconds"] = nlohmann::json::array();
    for (const auto& [name, seconds] : solid->stage_seconds) steps.push_back({{"stage", name}, {"seconds", seconds}});
    times.push_back({{"stage", "solid"}, {"seconds", solid->seconds}});
  }
  j[kFinishedKey] = true;
  return j;
}

std::optional<ModelSummary> readFinishedModel(const std::string& model_json) {
  std::ifstream in(model_json);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.value(kFinishedKey, false)) return std::nullopt;
    ModelSummary m;
    m.input = j.value(kInputKey, std::string());
    const nlohmann::json& counts = j.at(kCountsKey);
    m.surfaces = counts.at(kSurfacesKey).get<size_t>();
    m.curves = counts.at(kCurvesKey).get<size_t>();
    m.vertices = counts.at(kVerticesKey).get<size_t>();
    if (j.contains(kBrepKey)) {
      m.solid_valid = j[kBrepKey].at(kValidKey).get<bool>();
      m.volume = j[kBrepKey].at(kVolumeKey).get<double>();
    }
    return m;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace nvd::fit
