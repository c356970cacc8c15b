#include "cad/ground_truth_json.h"

#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>

#include <nlohmann/json.hpp>

namespace nvd::cad {
namespace {

nlohmann::json vec(const Vec3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json surfaceJson(const GtSurface& s, int index, int id) {
  nlohmann::json j{{"index", index}, {"id", id}, {"type", surfaceTypeName(s.type)}, {"kind", s.kind},
                   {"area", s.area}};
  switch (s.type) {
    case SurfaceType::Plane:
      j["point"] = vec(s.location);
      j["normal"] = vec(s.axis);
      break;
    case SurfaceType::Cylinder:
      j["axis_point"] = vec(s.location);
      j["axis"] = vec(s.axis);
      j["radius"] = s.radius;
      break;
    case SurfaceType::Cone:
      j["axis_point"] = vec(s.location);
      j["axis"] = vec(s.axis);
      j["radius_at_axis_point"] = s.radius;
      j["semi_angle"] = s.semi_angle;
      j["apex"] = vec(s.apex);
      break;
    case SurfaceType::Sphere:
      j["center"] = vec(s.location);
      j["radius"] = s.radius;
      break;
    case SurfaceType::Torus:
      j["center"] = vec(s.location);
      j["axis"] = vec(s.axis);
      j["major_radius"] = s.radius;
      j["minor_radius"] = s.minor_radius;
      break;
    case SurfaceType::Other:
      break;
  }
  if (s.type != SurfaceType::Plane && s.type != SurfaceType::Other) j["x_direction"] = vec(s.x_direction);
  if (s.faces.size() > 1) j["faces"] = s.faces.size();  // merged: faces of the file on this surface
  return j;
}

nlohmann::json curveJson(const GtCurve& c, int index) {
  nlohmann::json j{{"index", index},   {"id", index},        {"type", curveTypeName(c.type)},
                   {"kind", c.kind},   {"range", {c.first, c.last}}, {"start", vec(c.start)},
                   {"end", vec(c.end)}, {"length", c.length}, {"closed", c.closed},
                   {"smooth", c.smooth},  {"surfaces", c.surfaces}};
  switch (c.type) {
    case CurveType::Line:
      j["point"] = vec(c.location);
      j["direction"] = vec(c.direction);
      break;
    case CurveType::Circle:
      j["center"] = vec(c.location);
      j["normal"] = vec(c.direction);
      j["x_direction"] = vec(c.x_direction);
      j["radius"] = c.radius;
      break;
    case CurveType::Ellipse:
      j["center"] = vec(c.location);
      j["normal"] = vec(c.direction);
      j["major_direction"] = vec(c.x_direction);
      j["major_radius"] = c.radius;
      j["minor_radius"] = c.minor_radius;
      break;
    case CurveType::Other:
      break;
  }
  if (c.edges.size() > 1) {  // merged: the range is its first edge's only
    j["edges"] = c.edges.size();
    j.erase("range");
  }
  return j;
}

}  // namespace

nlohmann::json groundTruthToJson(const GroundTruth& gt, const std::string& source_path) {
  nlohmann::json j;
  j["source"] = source_path;
  j["frame"] = {{"center", vec(gt.frame.center)},
                {"scale", gt.frame.scale},
                {"rule", "canonical = (user - center) * scale; bbox diagonal 1.6"}};
  // points.ply, the layout files and labels.npy are all in the canonical frame already: a
  // reconstruction of points.ply uses the identity, so its grid is the labels' grid.
  j["grid_frame"] = {{"center", {0.0, 0.0, 0.0}},
                     {"scale", 1.0},
                     {"applies_to", "points.ply, labels.npy, nearest.npy and the layout files of this folder"}};
  GProp_GProps volume;
  BRepGProp::VolumeProperties(gt.shape, volume);
  j["volume"] = volume.Mass();  // canonical units^3 (0 for an open shell)
  j["id_convention"] = "curves [0,Nc), surfaces [Nc,Nc+Ns), corners [Nc+Ns,Nc+Ns+Nv)";
  j["counts"] = {{"surfaces", gt.surfaces.size()}, {"curves", gt.curves.size()}, {"corners", gt.corners.size()},
                 {"fe", gt.feCount()},          {"ev", gt.evCount()},       {"seam_edges", gt.seam_edges},
                 {"degenerate_edges", gt.degenerate_edges}};
  // Present when faces on one surface were merged (a per-face gt.json is as it always was):
  // what the file had, and the edges dropped between two faces of one surface.
  if (gt.primitives == GtPrimitives::PerPrimitive) {
    j["primitives"] = "faces on one surface merged";
    j["counts"]["faces"] = gt.faceCount();
    j["counts"]["edges"] = gt.edgeCount();
    j["counts"]["inner_edges"] = gt.inner_edges;
  }
  auto& surfaces = j["surfaces"] = nlohmann::json::array();
  for (size_t s = 0; s < gt.surfaces.size(); ++s) {
    nlohmann::json sj = surfaceJson(gt.surfaces[s], int(s), gt.surfaceId(int(s)));
    sj["curves"] = gt.surface_curves[s];
    surfaces.push_back(std::move(sj));
  }
  auto& curves = j["curves"] = nlohmann::json::array();
  for (size_t c = 0; c < gt.curves.size(); ++c) {
    nlohmann::json cj = curveJson(gt.curves[c], int(c));
    cj["corners"] = gt.curve_corners[c];
    curves.push_back(std::move(cj));
  }
  auto& corners = j["corners"] = nlohmann::json::array();
  for (size_t v = 0; v < gt.corners.size(); ++v)
    corners.push_back({{"index", v}, {"id", gt.cornerId(int(v))}, {"position", vec(gt.corners[v].position)}});
  return j;
}

}  // namespace nvd::cad
