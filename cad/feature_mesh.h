#pragma once
// The canonical shape's triangulation as one triangle soup that remembers the B-Rep: each
// triangle carries its surface index, each mesh node lying on a curve carries that curve's
// primitive id (or the corner's id for the node at a corner), and each mesh edge lying
// along a curve is recorded with the curve's id. Seam and degenerate edges are not
// curves, so their mesh nodes and edges stay unlabelled. Built from BRepMesh's
// per-face triangulations and the edges' Poly_PolygonOnTriangulation.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "cad/ground_truth.h"

namespace nvd::cad {

struct FeatureMesh {
  std::vector<Vec3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> triangle_surface;   // surface index (not primitive id)
  std::vector<int> vertex_feature;     // primitive id of the curve/corner the node is on, or -1
  std::unordered_map<uint64_t, int> edge_curve;  // key edgeKey(a,b) -> curve primitive id
  int untriangulated_faces = 0;        // faces BRepMesh left empty: absent from the mesh

  static uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
  }
};

// The shape must be triangulated (extractGroundTruth does it).
FeatureMesh buildFeatureMesh(const GroundTruth& gt);

}  // namespace nvd::cad
