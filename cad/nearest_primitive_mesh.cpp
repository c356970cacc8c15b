#include "cad/nearest_primitive_mesh.h"

#include <Eigen/Geometry>
#include <cmath>

namespace nvd::cad {

MeshNearestPrimitive::MeshNearestPrimitive(const GroundTruth& gt) : MeshNearestPrimitive(gt, buildFeatureMesh(gt)) {}

MeshNearestPrimitive::MeshNearestPrimitive(const GroundTruth& gt, FeatureMesh mesh) : gt_(gt), mesh_(std::move(mesh)) {
  bvh_ = std::make_unique<TriangleBvh>(mesh_.vertices, mesh_.triangles);
}

MeshNearestPrimitive::Result MeshNearestPrimitive::query(const Vec3d& p, int hint_triangle, double relative_slack) const {
  Result r;
  if (mesh_.triangles.empty()) return r;
  const TriangleBvh::Hit hit = bvh_->closest(p, hint_triangle, relative_slack);
  r.triangle = hit.triangle;
  r.distance = std::sqrt(hit.squared_distance);
  r.foot = hit.point;
  r.primitive = gt_.surfaceId(mesh_.triangle_surface[hit.triangle]);
  const Eigen::Vector3i& t = mesh_.triangles[hit.triangle];
  const int surface = mesh_.triangle_surface[hit.triangle];
  const Vec3d centroid = (mesh_.vertices[t[0]] + mesh_.vertices[t[1]] + mesh_.vertices[t[2]]) / 3.0;
  // Which side of a smooth crease p is on: compare the offset p - foot with the direction
  // from the foot into this triangle, both taken in the triangle's plane.
  auto resolveSmooth = [&](int curve_id) {
    const GtCurve& curve = gt_.curves[curve_id];
    if (!curve.smooth || curve.surfaces.size() != 2) return curve_id;
    const Vec3d normal = (mesh_.vertices[t[1]] - mesh_.vertices[t[0]]).cross(mesh_.vertices[t[2]] - mesh_.vertices[t[0]]);
    Vec3d inward = centroid - hit.point;
    Vec3d offset = p - hit.point;
    if (normal.squaredNorm() > 0) {
      const Vec3d n = normal.normalized();
      inward -= inward.dot(n) * n;
      offset -= offset.dot(n) * n;
    }
    const int other = curve.surfaces[0] == surface ? curve.surfaces[1] : curve.surfaces[0];
    return gt_.surfaceId(offset.dot(inward) >= 0.0 ? surface : other);
  };
  auto onEdge = [&](int a, int b) {
    auto it = mesh_.edge_curve.find(FeatureMesh::edgeKey(a, b));
    if (it != mesh_.edge_curve.end()) r.primitive = resolveSmooth(it->second);
  };
  auto onNode = [&](int v) {
    const int feature = mesh_.vertex_feature[v];
    if (feature < 0) return;
    r.primitive = feature < gt_.surfaceId(0) ? resolveSmooth(feature) : feature;
  };
  switch (hit.region) {
    case TriangleRegion::VertexA: onNode(t[0]); break;
    case TriangleRegion::VertexB: onNode(t[1]); break;
    case TriangleRegion::VertexC: onNode(t[2]); break;
    case TriangleRegion::EdgeAB: onEdge(t[0], t[1]); break;
    case TriangleRegion::EdgeBC: onEdge(t[1], t[2]); break;
    case TriangleRegion::EdgeCA: onEdge(t[2], t[0]); break;
    case TriangleRegion::Interior: break;
  }
  return r;
}

}  // namespace nvd::cad
