#pragma once
// Analytic test shapes (sphere, box, closed cylinder) in the canonical frame (bbox centre at
// the origin, bbox diagonal 1.6), with exact closest points and a Poisson-disk-like sampler
// (greedy dart throwing, as the reference's 10k-point inputs are Poisson-disk samples). Used
// by the UDF accuracy tests and benchmarks, and by anything that needs a known surface.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry.h"

namespace nvd::grid {

enum class ShapeKind { Sphere, Box, Cylinder };

class AnalyticShape {
 public:
  static AnalyticShape make(ShapeKind kind);
  static AnalyticShape fromName(const std::string& name);  // "sphere", "box", "cylinder"

  const std::string& name() const { return name_; }
  Vec3d closestPoint(const Vec3d& x) const;
  double distance(const Vec3d& x) const { return (closestPoint(x) - x).norm(); }
  double area() const;
  // n samples with outward normals; same seed, same cloud.
  PointCloud sample(int n, uint32_t seed) const;
  // Box only: the 12 triangles of its faces (empty for other kinds).
  TriangleMesh boxMesh() const;
  Vec3d halfExtent() const { return half_; }

 private:
  // A planar rectangle (centre, two in-plane half-axes) or the side of the cylinder.
  struct Patch {
    enum Type { Rectangle, Disk, CylinderSide } type;
    Vec3d centre, u, v, normal;  // rectangle: half-axes u, v; disk: radius |u|
    double area;
  };
  Vec3d closestOn(const Patch& p, const Vec3d& x) const;
  Vec3d samplePatch(const Patch& p, std::mt19937_64& rng, Vec3d& normal) const;

  ShapeKind kind_ = ShapeKind::Sphere;
  std::string name_;
  Vec3d half_ = Vec3d::Zero();  // box half extents; cylinder (r, r, half height); sphere (R,R,R)
  std::vector<Patch> patches_;
};

}  // namespace nvd::grid
