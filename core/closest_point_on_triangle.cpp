#include "core/closest_point_on_triangle.h"

namespace nvd {

// Ericson, Real-Time Collision Detection §5.1.5. With d1 = ab·ap, d2 = ac·ap (and likewise
// d3, d4 from b, d5, d6 from c), p is in a vertex's Voronoi region when both its edge
// projections point away (e.g. d1 <= 0 and d2 <= 0 for a); in an edge's region when the
// barycentric coordinate opposite the edge (vc = d1 d4 - d3 d2 for ab) is <= 0 and p projects
// inside the edge, giving the point at parameter d1 / (d1 - d3) along it; otherwise it
// projects into the interior at barycentric (va, vb, vc) / (va + vb + vc).
template <class Scalar>
ClosestPointOnTriangle<Scalar> closestPointOnTriangle(const Eigen::Matrix<Scalar, 3, 1>& p,
                                                      const Eigen::Matrix<Scalar, 3, 1>& a,
                                                      const Eigen::Matrix<Scalar, 3, 1>& b,
                                                      const Eigen::Matrix<Scalar, 3, 1>& c) {
  using Vec = Eigen::Matrix<Scalar, 3, 1>;
  constexpr Scalar zero(0);
  const Vec ab = b - a, ac = c - a, ap = p - a;
  const Scalar d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= zero && d2 <= zero) return {a, TriangleRegion::VertexA};
  const Vec bp = p - b;
  const Scalar d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= zero && d4 <= d3) return {b, TriangleRegion::VertexB};
  const Scalar vc = d1 * d4 - d3 * d2;
  if (vc <= zero && d1 >= zero && d3 <= zero) return {a + ab * (d1 / (d1 - d3)), TriangleRegion::EdgeAB};
  const Vec cp = p - c;
  const Scalar d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= zero && d5 <= d6) return {c, TriangleRegion::VertexC};
  const Scalar vb = d5 * d2 - d1 * d6;
  if (vb <= zero && d2 >= zero && d6 <= zero) return {a + ac * (d2 / (d2 - d6)), TriangleRegion::EdgeCA};
  const Scalar va = d3 * d6 - d5 * d4;
  if (va <= zero && (d4 - d3) >= zero && (d5 - d6) >= zero)
    return {b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), TriangleRegion::EdgeBC};
  const Scalar denom = Scalar(1) / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), TriangleRegion::Interior};
}

template ClosestPointOnTriangle<float> closestPointOnTriangle(const Eigen::Vector3f&, const Eigen::Vector3f&,
                                                              const Eigen::Vector3f&, const Eigen::Vector3f&);
template ClosestPointOnTriangle<double> closestPointOnTriangle(const Eigen::Vector3d&, const Eigen::Vector3d&,
                                                               const Eigen::Vector3d&, const Eigen::Vector3d&);

}  // namespace nvd
