#include "bench/ransac/write_ransac_output.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "eval/evaluation_layout.h"

namespace nvd::ransac {

namespace {

nlohmann::json vec(const Vec3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json shapeJson(const RansacShape& s) {
  nlohmann::json j;
  j["type"] = shapeTypeName(s.type);
  j["points"] = s.assigned.size();
  switch (s.type) {
    case ShapeType::Plane:
      j["point"] = vec(s.location);
      j["normal"] = vec(s.axis);
      break;
    case ShapeType::Cylinder:
      j["axis_point"] = vec(s.location);
      j["axis"] = vec(s.axis);
      j["radius"] = s.radius;
      break;
    case ShapeType::Cone:
      j["apex"] = vec(s.location);
      j["axis"] = vec(s.axis);
      j["half_angle"] = s.half_angle;
      break;
    case ShapeType::Sphere:
      j["center"] = vec(s.location);
      j["radius"] = s.radius;
      break;
    case ShapeType::Torus:
      j["center"] = vec(s.location);
      j["axis"] = vec(s.axis);
      j["major_radius"] = s.radius;
      j["minor_radius"] = s.minor_radius;
      break;
  }
  return j;
}

}  // namespace

void writeRansacOutput(const std::string& dir, const RunDescription& run, const RansacResult& result,
                       const std::vector<RansacShape>& user_shapes, const std::vector<Vec3d>& user_points,
                       const CanonicalFrame& frame) {
  // CGAL assigns a point when its own distance is <= epsilon. For cones whose three sample
  // normals were almost parallel, the apex lands ~1e15 away with a zero angle and CGAL's
  // distance |cos(a) l - sin(a) b| loses every digit to cancellation, so it "assigns" points
  // the shape does not pass near. Projecting those would move them far off the part; they
  // are kept where they are instead (still labelled with CGAL's shape) and counted.
  const double trusted_distance = frame.lengthToUser(kTrustedProjectionEpsilons * result.parameters.epsilon);
  eval::EvaluationLayout layout;
  layout.surfaces.resize(user_shapes.size());
  std::vector<size_t> unprojected(user_shapes.size(), 0);
  for (size_t s = 0; s < user_shapes.size(); ++s)
    for (size_t i : user_shapes[s].assigned) {
      const Vec3d& p = user_points[i];
      const Vec3d q = projectOntoShape(user_shapes[s], p);
      const bool trusted = q.allFinite() && (q - p).norm() <= trusted_distance;
      layout.surfaces[s].push_back((trusted ? q : p).cast<float>());
      if (!trusted) ++unprojected[s];
    }
  eval::writeEvaluationLayout(dir, layout);

  std::map<std::string, int> counts;
  for (const RansacShape& s : user_shapes) ++counts[shapeTypeName(s.type)];
  const ResolvedParameters& p = result.parameters;
  nlohmann::json j;
  j["method"] = result.method;
  j["input"] = run.input;
  j["params"] = run.params;
  j["seed"] = run.seed;
  j["points"] = run.point_count;
  j["normals"] = result.normals_estimated ? "estimated (CGAL jet, k=18, unoriented)" : "from input";
  // CGAL runs in the canonical frame (bbox diagonal 1.6); the shapes below are in the input frame.
  j["canonical_scale"] = frame.scale;
  j["canonical_parameters"] = {{"epsilon", p.epsilon},
                               {"cluster_epsilon", p.cluster_epsilon},
                               {"min_points", p.min_points},
                               {"probability", p.probability},
                               {"normal_threshold", p.normal_threshold},
                               {"mean_spacing", result.mean_spacing}};
  j["unassigned_points"] = result.unassigned;
  j["shape_counts"] = counts;
  j["normal_seconds"] = result.normal_seconds;
  j["detect_seconds"] = result.detect_seconds;
  j["shapes"] = nlohmann::json::array();
  size_t total_unprojected = 0;
  for (size_t s = 0; s < user_shapes.size(); ++s) {
    j["shapes"].push_back(shapeJson(user_shapes[s]));
    j["shapes"].back()["unprojected_points"] = unprojected[s];
    total_unprojected += unprojected[s];
  }
  j["unprojected_points"] = total_unprojected;

  const std::string path = (std::filesystem::path(dir) / "shapes.json").string();
  std::ofstream out(path, std::ios::binary);
  out << j.dump(2) << '\n';
  if (!out) throw Error(path + ": cannot write");
}

}  // namespace nvd::ransac
