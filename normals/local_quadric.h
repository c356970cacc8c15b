#pragma once
// A height quadric over a tangent frame: in the frame's coordinates (w along its normal axis,
// u and v across it) the surface is w = h(u, v) = c0 u^2 + c1 u v + c2 v^2 + c3 u + c4 v + c5,
// fitted by least squares over a neighbourhood. Second order is what a smooth patch needs
// (a plane's residual on a cylinder is its sagitta, the quadric's is the noise), and the
// height at a point's foot is what both the noise estimate and the denoising read off it.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "core/geometry.h"

namespace nvd::normals {

struct HeightQuadric {
  Vec3d origin = Vec3d::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // columns: normal axis, then two tangents
  Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();

  // The frame coordinates (w, u, v) of p.
  Vec3d local(const Vec3d& p) const { return frame.transpose() * (p - origin); }
  // h(u, v) at the foot of p.
  double heightAt(const Vec3d& p) const {
    const Vec3d q = local(p);
    return c[0] * q[1] * q[1] + c[1] * q[1] * q[2] + c[2] * q[2] * q[2] + c[3] * q[1] + c[4] * q[2] + c[5];
  }
  // p's signed distance along the normal axis from the quadric (positive above it).
  double residual(const Vec3d& p) const { return local(p)[0] - heightAt(p); }
};

// The quadric of the points `members` of `points` over the given frame; nullopt for fewer than
// 6 members or a fit that is not finite.
std::optional<HeightQuadric> fitHeightQuadric(const std::vector<Vec3f>& points, const std::vector<int>& members,
                                              const Vec3d& origin, const Eigen::Matrix3d& frame);

// A right-handed frame whose first column is `normal` (unit), the tangents in any rotation.
Eigen::Matrix3d frameAround(const Vec3d& normal);

}  // namespace nvd::normals
