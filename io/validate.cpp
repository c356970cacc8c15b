#include "io/validate.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace nvd::io {

namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", v);
  return s;
}

void checkFinite(const std::vector<Vec3f>& points, const std::string& source, const char* what) {
  for (size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw Error(source + ": " + what + " " + std::to_string(i) + " has a NaN/Inf coordinate (" +
                  number(points[i].x()) + ", " + number(points[i].y()) + ", " + number(points[i].z()) + ")");
}

// Throws when the points do not span three dimensions; `what` is "points" or "vertices".
void checkExtent(const std::vector<Vec3f>& points, const std::string& source, const char* what) {
  const ShapeExtent extent = measureExtent(points);
  const double diagonal = extent.diagonal();
  const std::string n = std::to_string(points.size());
  if (!(diagonal > 0.0))
    throw Error(source + ": all " + n + " " + what + " are coincident; a solid part needs 3D extent");
  if (extent.spread[1] < kFlatnessTolerance * diagonal)
    throw Error(source + ": all " + n + " " + what + " are collinear (spread off the line is " +
                number(extent.spread[1] / diagonal) + " of the bbox diagonal); a solid part needs 3D extent");
  if (extent.spread[2] < kFlatnessTolerance * diagonal)
    throw Error(source + ": all " + n + " " + what + " are coplanar (spread off the plane is " +
                number(extent.spread[2] / diagonal) + " of the bbox diagonal); a solid part needs 3D extent");
}

}  // namespace

ShapeExtent measureExtent(const std::vector<Vec3f>& points) {
  ShapeExtent extent;
  if (points.empty()) return extent;
  Vec3d mean = Vec3d::Zero();
  for (const auto& p : points) {
    const Vec3d q = p.cast<double>();
    extent.box.extend(q);
    mean += q;
  }
  mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Vec3d d = p.cast<double>() - mean;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= double(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  for (int k = 0; k < 3; ++k) {  // eigenvalues come in ascending order
    extent.spread[k] = std::sqrt(std::max(0.0, solver.eigenvalues()[2 - k]));
    extent.axes[k] = solver.eigenvectors().col(2 - k);
  }
  return extent;
}

void validatePointCloud(const PointCloud& cloud, const std::string& source) {
  if (!cloud.normals.empty() && cloud.normals.size() != cloud.points.size())
    throw Error(source + ": has " + std::to_string(cloud.normals.size()) + " normals for " +
                std::to_string(cloud.points.size()) + " points");
  if (cloud.points.size() < kMinPoints)
    throw Error(source + ": has only " + std::to_string(cloud.points.size()) + " points; at least " +
                std::to_string(kMinPoints) + " are needed");
  checkFinite(cloud.points, source, "point");
  checkFinite(cloud.normals, source, "normal");
  checkExtent(cloud.points, source, "points");
}

void validateMesh(const TriangleMesh& mesh, const std::string& source) {
  if (mesh.triangles.empty()) throw Error(source + ": mesh has no triangles");
  const int n = int(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] < 0 || mesh.triangles[t][c] >= n)
        throw Error(source + ": face index out of range: triangle " + std::to_string(t) + " uses vertex " +
                    std::to_string(mesh.triangles[t][c]) + " of " + std::to_string(n));
  checkFinite(mesh.vertices, source, "vertex");
  checkExtent(mesh.vertices, source, "vertices");
}

}  // namespace nvd::io
