#pragma once
// Closest point of triangle (a, b, c) to p, with the feature it lies on (a vertex, an edge
// or the interior). Instantiated for double (cad/: exact ground truth, Voronoi labels) and
// float (grid/: the CPU reference of shaders/udf_geometry.glsl, whose float arithmetic it
// repeats operation for operation so GPU and CPU agree to rounding).
#include <cstdint>

#include <Eigen/Core>

namespace nvd {

enum class TriangleRegion : uint8_t { VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA, Interior };

template <class Scalar>
struct ClosestPointOnTriangle {
  Eigen::Matrix<Scalar, 3, 1> point;
  TriangleRegion region;
};

template <class Scalar>
ClosestPointOnTriangle<Scalar> closestPointOnTriangle(const Eigen::Matrix<Scalar, 3, 1>& p,
                                                      const Eigen::Matrix<Scalar, 3, 1>& a,
                                                      const Eigen::Matrix<Scalar, 3, 1>& b,
                                                      const Eigen::Matrix<Scalar, 3, 1>& c);

extern template ClosestPointOnTriangle<float> closestPointOnTriangle(const Eigen::Vector3f&, const Eigen::Vector3f&,
                                                                     const Eigen::Vector3f&, const Eigen::Vector3f&);
extern template ClosestPointOnTriangle<double> closestPointOnTriangle(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                                      const Eigen::Vector3d&, const Eigen::Vector3d&);

}  // namespace nvd
