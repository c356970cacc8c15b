#include "grid/analytic_shapes.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/error.h"

namespace nvd::grid {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDiagonal = 1.6;
}  // namespace

AnalyticShape AnalyticShape::make(ShapeKind kind) {
  AnalyticShape s;
  s.kind_ = kind;
  if (kind == ShapeKind::Sphere) {
    s.name_ = "sphere";
    s.half_ = Vec3d::Constant(kDiagonal / (2.0 * std::sqrt(3.0)));
  } else if (kind == ShapeKind::Box) {
    s.name_ = "box";
    const Vec3d sides(1.0, 0.7, 0.5);
    s.half_ = sides * (kDiagonal / sides.norm()) * 0.5;
    const Vec3d h = s.half_;
    const Vec3d ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
    for (int sign = -1; sign <= 1; sign += 2) {
      s.patches_.push_back({Patch::Rectangle, sign * h.x() * ex, h.y() * ey, h.z() * ez, sign * ex, 4 * h.y() * h.z()});
      s.patches_.push_back({Patch::Rectangle, sign * h.y() * ey, h.x() * ex, h.z() * ez, sign * ey, 4 * h.x() * h.z()});
      s.patches_.push_back({Patch::Rectangle, sign * h.z() * ez, h.x() * ex, h.y() * ey, sign * ez, 4 * h.x() * h.y()});
    }
  } else {
    s.name_ = "cylinder";
    // radius r, height 2r: bbox (2r, 2r, 2r) scaled to diagonal 1.6.
    const double r = kDiagonal / (2.0 * std::sqrt(3.0));
    s.half_ = Vec3d(r, r, r);
    s.patches_.push_back({Patch::CylinderSide, Vec3d::Zero(), Vec3d(r, 0, 0), Vec3d(0, 0, r), Vec3d::Zero(),
                          2 * kPi * r * 2 * r});
    for (int sign = -1; sign <= 1; sign += 2)
      s.patches_.push_back({Patch::Disk, Vec3d(0, 0, sign * r), Vec3d(r, 0, 0), Vec3d::Zero(), Vec3d(0, 0, sign),
                            kPi * r * r});
  }
  return s;
}

AnalyticShape AnalyticShape::fromName(const std::string& name) {
  if (name == "sphere") return make(ShapeKind::Sphere);
  if (name == "box") return make(ShapeKind::Box);
  if (name == "cylinder") return make(ShapeKind::Cylinder);
  throw Error("unknown analytic shape '" + name + "' (expected sphere, box or cylinder)");
}

double AnalyticShape::area() const {
  if (kind_ == ShapeKind::Sphere) return 4 * kPi * half_.x() * half_.x();
  double a = 0;
  for (const auto& p : patches_) a += p.area;
  return a;
}

Vec3d AnalyticShape::closestOn(const Patch& p, const Vec3d& x) const {
  const Vec3d rel = x - p.centre;
  if (p.type == Patch::Rectangle) {
    const double lu = p.u.norm(), lv = p.v.norm();
    const Vec3d eu = p.u / lu, ev = p.v / lv;
    return p.centre + std::clamp(rel.dot(eu), -lu, lu) * eu + std::clamp(rel.dot(ev), -lv, lv) * ev;
  }
  if (p.type == Patch::Disk) {
    const double r = p.u.norm();
    Vec3d t = rel - rel.dot(p.normal) * p.normal;
    if (t.norm() > r) t *= r / t.norm();
    return p.centre + t;
  }
  const double r = p.u.norm(), h = p.v.norm();
  Vec3d radial(rel.x(), rel.y(), 0);
  radial = radial.norm() > 0 ? Vec3d(radial / radial.norm()) : Vec3d(1, 0, 0);
  return Vec3d(0, 0, std::clamp(rel.z(), -h, h)) + r * radial;
}

Vec3d AnalyticShape::closestPoint(const Vec3d& x) const {
  if (kind_ == ShapeKind::Sphere) {
    const double n = x.norm();
    return n > 0 ? Vec3d(x / n * half_.x()) : Vec3d(half_.x(), 0, 0);
  }
  Vec3d best = closestOn(patches_[0], x);
  for (size_t i = 1; i < patches_.size(); ++i) {
    const Vec3d q = closestOn(patches_[i], x);
    if ((q - x).squaredNorm() < (best - x).squaredNorm()) best = q;
  }
  return best;
}

Vec3d AnalyticShape::samplePatch(const Patch& p, std::mt19937_64& rng, Vec3d& normal) const {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  if (p.type == Patch::Rectangle) {
    normal = p.normal;
    return p.centre + u(rng) * p.u + u(rng) * p.v;
  }
  if (p.type == Patch::Disk) {
    normal = p.normal;
    const double r = p.u.norm() * std::sqrt(unit(rng)), a = 2 * kPi * unit(rng);
    return p.centre + Vec3d(r * std::cos(a), r * std::sin(a), 0);
  }
  const double a = 2 * kPi * unit(rng);
  normal = Vec3d(std::cos(a), std::sin(a), 0);
  return p.u.norm() * normal + Vec3d(0, 0, u(rng) * p.v.norm());
}

PointCloud AnalyticShape::sample(int n, uint32_t seed) const {
  if (n <= 0) throw Error("analytic shape: sample count must be positive");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  const double total = area();
  auto draw = [&](Vec3d& normal) -> Vec3d {
    if (kind_ == ShapeKind::Sphere) {
      Vec3d d;
      do d = Vec3d(sym(rng), sym(rng), sym(rng));
      while (d.squaredNorm() > 1.0 || d.squaredNorm() < 1e-12);
      normal = d.normalized();
      return normal * half_.x();
    }
    double pick = unit(rng) * total;
    size_t i = 0;
    while (i + 1 < patches_.size() && pick > patches_[i].area) pick -= patches_[i++].area;
    return samplePatch(patches_[i], rng, normal);
  };
  // Greedy dart throwing with a hash grid: a candidate is kept when no kept sample lies
  // within r; r = 0.75 sqrt(A/n) leaves the sampler short of saturation, so n are reached.
  const double r = 0.75 * std::sqrt(total / n);
  std::unordered_map<int64_t, std::vector<int>> buckets;
  auto key = [&](const Vec3d& p, int dx, int dy, int dz) {
    const int64_t x = int64_t(std::floor(p.x() / r)) + dx, y = int64_t(std::floor(p.y() / r)) + dy,
                  z = int64_t(std::floor(p.z() / r)) + dz;
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  PointCloud cloud;
  for (int attempt = 0; int(cloud.size()) < n && attempt < 200 * n; ++attempt) {
    Vec3d normal;
    const Vec3d p = draw(normal);
    bool free_spot = attempt >= 100 * n;  // never loop forever: accept anything late on
    if (!free_spot) {
      free_spot = true;
      for (int dx = -1; dx <= 1 && free_spot; ++dx)
        for (int dy = -1; dy <= 1 && free_spot; ++dy)
          for (int dz = -1; dz <= 1 && free_spot; ++dz) {
            auto it = buckets.find(key(p, dx, dy, dz));
            if (it == buckets.end()) continue;
            for (int j : it->second)
              if ((cloud.points[j].cast<double>() - p).norm() < r) { free_spot = false; break; }
          }
    }
    if (!free_spot) continue;
    buckets[key(p, 0, 0, 0)].push_back(int(cloud.size()));
    cloud.points.push_back(p.cast<float>());
    cloud.normals.push_back(normal.cast<float>());
  }
  return cloud;
}

TriangleMesh AnalyticShape::boxMesh() const {
  TriangleMesh m;
  if (kind_ != ShapeKind::Box) return m;
  for (int c = 0; c < 8; ++c)
    m.vertices.push_back(Vec3f(float((c & 1 ? 1 : -1) * half_.x()), float((c & 2 ? 1 : -1) * half_.y()),
                               float((c & 4 ? 1 : -1) * half_.z())));
  const int quads[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back(Eigen::Vector3i(q[0], q[1], q[2]));
    m.triangles.push_back(Eigen::Vector3i(q[0], q[2], q[3]));
  }
  return m;
}

}  // namespace nvd::grid
