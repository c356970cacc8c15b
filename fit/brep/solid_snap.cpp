#include "fit/brep/solid_snap.h"

#include <Eigen/Dense>
#include <cmath>

namespace nvd::fit {

int snapTangencies(std::vector<Surface>& s, double tol, double angle) {
  const double sin_angle = std::sin(angle);
  int snapped = 0;
  auto moved = [&](const Surface& a, const Surface& b) {
    return (a.location - b.location).norm() > 1e-12 || (a.axis - b.axis).norm() > 1e-12 ||
           std::abs(a.radius - b.radius) > 1e-12;
  };
  for (size_t i = 0; i < s.size(); ++i) {
    Surface c = s[i];
    if (c.type == SurfaceType::Cylinder) {
      // Planes parallel to the axis whose distance from it is r within tol.
      std::vector<std::pair<Vec3d, double>> rows;  // n . x = t
      std::vector<Vec3d> normals;
      for (size_t p = 0; p < s.size(); ++p) {
        if (s[p].type != SurfaceType::Plane) continue;
        const Vec3d& n = s[p].axis;
        if (std::abs(n.dot(c.axis)) > sin_angle) continue;
        const double dist = n.dot(c.location - s[p].location);
        if (std::abs(std::abs(dist) - c.radius) > tol) continue;
        const double side = dist >= 0 ? 1.0 : -1.0;
        rows.push_back({n, n.dot(s[p].location) + side * c.radius});
        normals.push_back(n);
      }
      if (rows.empty()) continue;
      // Axis exactly parallel to the planes: perpendicular to their normals.
      Vec3d a = c.axis;
      for (const Vec3d& n : normals) a = (a - a.dot(n) * n).normalized();
      for (const Vec3d& n : normals)
        if (std::abs(a.dot(n)) > 1e-9) a = (a - a.dot(n) * n).normalized();  // second pass (2 planes)
      if (std::abs(a.dot(c.axis)) < std::cos(angle)) continue;
      c.axis = a;
      Eigen::MatrixXd N(rows.size(), 3);
      Eigen::VectorXd r(rows.size());
      for (size_t k = 0; k < rows.size(); ++k) {
        N.row(k) = rows[k].first.transpose();
        r[k] = rows[k].second - rows[k].first.dot(c.location);
      }
      const Eigen::Vector3d delta = N.completeOrthogonalDecomposition().solve(r);
      if (delta.norm() > 2 * tol) continue;
      c.location += delta;
      orthonormalizeFrame(c);
    } else if (c.type == SurfaceType::Sphere) {
      for (size_t p = 0; p < s.size(); ++p) {
        if (s[p].type != SurfaceType::Plane) continue;
        const Vec3d& n = s[p].axis;
        const double dist = n.dot(c.location - s[p].location);
        if (std::abs(std::abs(dist) - c.radius) > tol) continue;
        c.location += ((dist >= 0 ? 1.0 : -1.0) * c.radius - dist) * n;
      }
    } else if (c.type == SurfaceType::Torus) {
      for (size_t p = 0; p < s.size(); ++p) {
        if (s[p].type != SurfaceType::Plane) continue;
        const Vec3d& n = s[p].axis;
        if (n.cross(c.axis).norm() > sin_angle) continue;
        const double dist = n.dot(c.location - s[p].location);
        if (std::abs(std::abs(dist) - c.minor_radius) > tol) continue;
        c.axis = c.axis.dot(n) >= 0 ? n : Vec3d(-n);
        c.location += ((dist >= 0 ? 1.0 : -1.0) * c.minor_radius - dist) * n;
        orthonormalizeFrame(c);
      }
      for (size_t q = 0; q < s.size(); ++q) {
        if (s[q].type != SurfaceType::Cylinder) continue;
        const Surface& y = s[q];
        if (y.axis.cross(c.axis).norm() > sin_angle) continue;
        const Vec3d off = c.location - y.location;
        const Vec3d radial = off - off.dot(y.axis) * y.axis;
        if (radial.norm() > tol) continue;
        const double outer = y.radius + c.minor_radius, inner = y.radius - c.minor_radius;
        const double R = std::abs(c.radius - outer) < std::abs(c.radius - inner) ? outer : inner;
        if (std::abs(c.radius - R) > tol) continue;
        c.location -= radial;
        c.axis = c.axis.dot(y.axis) >= 0 ? y.axis : Vec3d(-y.axis);
        c.radius = R;
        orthonormalizeFrame(c);
      }
    } else {
      continue;
    }
    if (moved(c, s[i])) {
      s[i] = c;
      ++snapped;
    }
  }
  return snapped;
}

bool sameSurface(const Surface& a, const Surface& b, double tol, double angle) {
  if (a.type != b.type) return false;
  const double cos_angle = std::cos(angle);
  const bool parallel = std::abs(a.axis.dot(b.axis)) >= cos_angle;
  const bool same_axis = a.axis.dot(b.axis) >= cos_angle;
  auto axisGap = [&]() {
    const Vec3d d = b.location - a.location;
    return (d - d.dot(a.axis) * a.axis).norm();
  };
  switch (a.type) {
    case SurfaceType::Plane: return parallel && std::abs(a.axis.dot(b.location - a.location)) < tol;
    case SurfaceType::Cylinder: return parallel && axisGap() < tol && std::abs(a.radius - b.radius) < tol;
    case SurfaceType::Sphere: return (a.location - b.location).norm() < tol && std::abs(a.radius - b.radius) < tol;
    case SurfaceType::Cone:
      return same_axis && (a.location - b.location).norm() < tol && std::abs(a.semi_angle - b.semi_angle) < angle;
    case SurfaceType::Torus:
      return parallel && (a.location - b.location).norm() < tol && std::abs(a.radius - b.radius) < tol &&
             std::abs(a.minor_radius - b.minor_radius) < tol;
    case SurfaceType::Other: break;
  }
  return false;
}

DistinctSurfaces distinctSurfaces(const std::vector<Surface>& input, const std::vector<std::vector<Vec3d>>& supports,
                                  double tol) {
  DistinctSurfaces out;
  const std::vector<Vec3d> none;
  for (size_t k = 0; k < input.size(); ++k) {
    if (input[k].type == SurfaceType::Other) continue;
    // The kept one's support is the group's: each part supports only its piece of the face.
    const std::vector<Vec3d>& own = k < supports.size() ? supports[k] : none;
    int same = -1;
    for (size_t u = 0; u < out.surfaces.size() && same < 0; ++u)
      if (sameSurface(out.surfaces[u], input[k], tol, 1e-4)) same = int(u);
    if (same >= 0) {
      ++out.duplicates;
      // An unrestricted part (no support) leaves the whole group unrestricted.
      std::vector<Vec3d>& group = out.support[same];
      if (own.empty() || group.empty()) group.clear();
      else group.insert(group.end(), own.begin(), own.end());
      continue;
    }
    out.surfaces.push_back(input[k]);
    out.input_index.push_back(int(k));
    out.support.push_back(own);
  }
  return out;
}

}  // namespace nvd::fit
