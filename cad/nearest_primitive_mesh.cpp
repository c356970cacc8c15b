#include "cad/nearest_primitive_mesh.h"

#include <cmath>

namespace nvd::cad {

MeshNearestPrimitive::MeshNearestPrimitive(const GroundTruth& gt) : gt_(gt), mesh_(buildFeatureMesh(gt)) {
  bvh_ = std::make_unique<TriangleBvh>(mesh_.vertices, mesh_.triangles);
}

MeshNearestPrimitive::Result MeshNearestPrimitive::query(const Vec3d& p, int hint_triangle) const {
  Result r;
  if (mesh_.triangles.empty()) return r;
  const TriangleBvh::Hit hit = bvh_->closest(p, hint_triangle);
  r.triangle = hit.triangle;
  r.distance = std::sqrt(hit.squared_distance);
  r.foot = hit.point;
  r.primitive = gt_.surfaceId(mesh_.triangle_surface[hit.triangle]);
  const Eigen::Vector3i& t = mesh_.triangles[hit.triangle];
  auto onEdge = [&](int a, int b) {
    auto it = mesh_.edge_curve.find(FeatureMesh::edgeKey(a, b));
    if (it != mesh_.edge_curve.end()) r.primitive = it->second;
  };
  auto onNode = [&](int v) {
    if (mesh_.vertex_feature[v] >= 0) r.primitive = mesh_.vertex_feature[v];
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
