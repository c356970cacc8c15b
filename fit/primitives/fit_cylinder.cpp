// Cylinder fit.
//
// Initial axis, two independent ways, both kept as candidates:
//  * from the normals: every normal of a cylinder is perpendicular to its axis, so the axis
//    is the direction d minimising sum (n_i.d)^2, the least eigenvector of sum n_i n_i^T
//    (insensitive to the normals' signs);
//  * from the points alone: along the true axis the points project onto a circle, along
//    any other direction onto a smeared ellipse; so directions of a hemisphere (Fibonacci
//    lattice) are scored by the RMS distance of the projected subsample to its algebraic
//    circle, and the best ones are polished by a shrinking pattern search. This works
//    without normals, and when the given normals are noisy or the arc is so short that
//    they hardly spread.
// Given an axis, the projected points' algebraic circle gives the axis point and radius.
// Each candidate is refined by Levenberg-Marquardt on a subsample over 5 parameters:
// two tilts of the axis in its initial frame (the axis is renormalised, so no constraint is
// needed), the axis point's two offsets perpendicular to the initial axis (sliding along
// the axis changes nothing) and the radius, with residual = distance to axis - radius. The
// best candidate is then refined on (an even subsample of) all points.
#include "fit/primitives/fit_cylinder.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/primitives/axial_refinement.h"
#include "fit/primitives/centroid.h"
#include "fit/primitives/fit_plane.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/primitives/levenberg_marquardt.h"

namespace nvd::fit {
namespace {

constexpr size_t kMinPoints = 8;
constexpr size_t kMaxSearchPoints = 128;
constexpr size_t kMaxCandidatePoints = 1024;
constexpr size_t kMaxRefinePoints = 8192;
constexpr int kSearchDirections = 256;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct CylinderGuess {
  Vec3d axis = Vec3d::UnitZ();
  Vec3d point = Vec3d::Zero();  // on the axis
  double radius = 0;
};

// The circle of the points (already centred and scaled) projected along `axis`, as a
// cylinder in the same coordinates, and its RMS distance.
std::optional<std::pair<CylinderGuess, double>> cylinderAlongAxis(const std::vector<Vec3d>& points, const Vec3d& axis,
                                                                  double max_radius) {
  const Vec3d x = axis.unitOrthogonal(), y = axis.cross(x);
  std::vector<Eigen::Vector2d> projected;
  projected.reserve(points.size());
  for (const Vec3d& p : points) projected.emplace_back(x.dot(p), y.dot(p));
  const auto circle = fitPlanarCircleAlgebraic(projected, max_radius);
  if (!circle) return std::nullopt;
  CylinderGuess guess;
  guess.axis = axis;
  guess.point = circle->centre.x() * x + circle->centre.y() * y;
  guess.radius = circle->radius;
  return std::make_pair(guess, circle->rms_distance);
}

double axisScore(const std::vector<Vec3d>& points, const Vec3d& axis, double max_radius) {
  const auto fit = cylinderAlongAxis(points, axis, max_radius);
  return fit ? fit->second : kInfinity;
}

// Shrinking pattern search over tilts of `axis`, from a step of `step` radians down to
// `final_step`. Bounded: on a flat patch every tilt towards an ever larger radius improves
// the score a little, and an unbounded search would walk for a second.
Vec3d polishAxis(const std::vector<Vec3d>& points, Vec3d axis, double step, double final_step, double max_radius) {
  double best = axisScore(points, axis, max_radius);
  for (int move = 0; step >= final_step && move < 60; ++move) {
    const Vec3d x = axis.unitOrthogonal(), y = axis.cross(x);
    bool moved = false;
    for (const Vec3d& tilt : {x, Vec3d(-x), y, Vec3d(-y)}) {
      const Vec3d trial = (axis + step * tilt).normalized();
      const double score = axisScore(points, trial, max_radius);
      if (score < best) {
        best = score;
        axis = trial;
        moved = true;
        break;
      }
    }
    if (!moved) step *= 0.5;
  }
  return axis;
}

// The best axes of a Fibonacci lattice over the hemisphere, at most `count`, pairwise
// more than ~20 degrees apart, each polished.
std::vector<Vec3d> searchAxes(const std::vector<Vec3d>& points, int count, double max_radius) {
  std::vector<std::pair<double, Vec3d>> scored;
  scored.reserve(kSearchDirections);
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSearchDirections; ++i) {
    const double z = (i + 0.5) / kSearchDirections;
    const double ring = std::sqrt(1.0 - z * z), phi = golden_angle * i;
    const Vec3d axis(ring * std::cos(phi), ring * std::sin(phi), z);
    scored.emplace_back(axisScore(points, axis, max_radius), axis);
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const double lattice_spacing = std::sqrt(2.0 * M_PI / kSearchDirections);
  std::vector<Vec3d> axes;
  for (const auto& [score, axis] : scored) {
    if (!std::isfinite(score) || int(axes.size()) >= count) break;
    bool separate = true;
    for (const Vec3d& kept : axes) separate = separate && std::abs(kept.dot(axis)) < std::cos(0.35);
    if (separate) axes.push_back(axis);
  }
  for (Vec3d& axis : axes) axis = polishAxis(points, axis, 0.5 * lattice_spacing, 2e-3, max_radius);
  return axes;
}

struct RefinedCylinder {
  CylinderGuess cylinder;
  double cost = kInfinity;  // mean squared residual
};

RefinedCylinder refineCylinder(const std::vector<Vec3d>& points, const std::vector<size_t>& indices,
                               const CylinderGuess& guess, int max_iterations) {
  const TiltedAxis start(guess.axis, guess.point);
  const auto residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const Vec3d axis = start.axis(params), point = start.point(params);
    for (size_t i = 0; i < indices.size(); ++i)
      r[Eigen::Index(i)] = axialCoordinates(points[indices[i]] - point, axis).radial - params[4];
  };
  Eigen::VectorXd params(5);
  params << 0, 0, 0, 0, guess.radius;
  RefinedCylinder refined;
  const double cost = refineMeanSquared(residuals, params, indices.size(), max_iterations);
  if (!std::isfinite(cost)) return refined;
  refined.cylinder.axis = start.axis(params);
  refined.cylinder.point = start.point(params);
  refined.cylinder.radius = std::abs(params[4]);
  refined.cost = cost;
  return refined;
}

}  // namespace

std::optional<PlanarCircle> fitPlanarCircleAlgebraic(const std::vector<Eigen::Vector2d>& points, double max_radius) {
  const size_t n = points.size();
  if (n < 3) return std::nullopt;
  const Eigen::Vector2d mean = centroidOf(points);
  const double scale = rmsDistanceFrom(points, mean);
  if (!std::isfinite(scale) || scale < 1e-300) return std::nullopt;
  // In centred unit-RMS coordinates w: w.w + D w.x + E w.y + F = 0.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& q : points) {
    const Eigen::Vector2d w = (q - mean) / scale;
    const Eigen::Vector3d row(w.x(), w.y(), 1.0);
    normal += row * row.transpose();
    rhs -= row * w.squaredNorm();
  }
  const Eigen::Vector3d coefficients = normal.ldlt().solve(rhs);
  if (!coefficients.allFinite()) return std::nullopt;
  const Eigen::Vector2d centre_scaled(-0.5 * coefficients[0], -0.5 * coefficients[1]);
  const double radius_squared = centre_scaled.squaredNorm() - coefficients[2];
  if (!(radius_squared > 0)) return std::nullopt;
  PlanarCircle circle;
  circle.centre = mean + scale * centre_scaled;
  circle.radius = scale * std::sqrt(radius_squared);
  if (!std::isfinite(circle.radius) || circle.radius > max_radius) return std::nullopt;
  double sum_squared = 0;
  for (const auto& q : points) {
    const double distance = (q - circle.centre).norm() - circle.radius;
    sum_squared += distance * distance;
  }
  circle.rms_distance = std::sqrt(sum_squared / double(n));
  return circle;
}

std::optional<Surface> fitCylinder(const FitPoints& input) {
  const size_t n = input.size();
  if (n < kMinPoints) return std::nullopt;
  const Vec3d centroid = centroidOf(input.points);
  if (!centroid.allFinite()) return std::nullopt;

  // Centred, unit-RMS copies of a small subsample for the search; collinear or coincident
  // points determine no cylinder.
  const std::vector<size_t> candidate_indices = strideSubsample(n, kMaxCandidatePoints);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t i : candidate_indices) {
    const Vec3d d = input.points[i] - centroid;
    covariance += d * d.transpose();
  }
  covariance /= double(candidate_indices.size());
  const Eigen::Vector3d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(spread[2] > 1e-20) || !(spread[1] > 1e-8 * spread[2])) return std::nullopt;
  const double scale = std::sqrt(spread.sum());
  std::vector<Vec3d> search_points;
  for (size_t i : strideSubsample(n, kMaxSearchPoints)) search_points.push_back((input.points[i] - centroid) / scale);
  const double max_radius_scaled = kMaxPrimitiveSize / scale;

  std::vector<CylinderGuess> guesses;
  const auto addGuess = [&](const Vec3d& axis) {
    if (const auto fit = cylinderAlongAxis(search_points, axis, max_radius_scaled)) {
      CylinderGuess guess = fit->first;
      guess.point = centroid + scale * guess.point;
      guess.radius *= scale;
      guesses.push_back(guess);
    }
  };
  if (input.hasNormals()) {
    Eigen::Matrix3d normal_spread = Eigen::Matrix3d::Zero();
    for (size_t i : candidate_indices) {
      const Vec3d& normal = input.normals[i];
      if (normal.allFinite()) normal_spread += normal * normal.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(normal_spread);
    if (eigen.info() == Eigen::Success && eigen.eigenvalues()[2] > 0) {
      addGuess(polishAxis(search_points, eigen.eigenvectors().col(0).normalized(), 0.02, 2e-3, max_radius_scaled));
    }
  }
  for (const Vec3d& axis : searchAxes(search_points, 2, max_radius_scaled)) addGuess(axis);
  if (guesses.empty()) return std::nullopt;

  RefinedCylinder best;
  for (const CylinderGuess& guess : guesses) {
    const RefinedCylinder refined = refineCylinder(input.points, candidate_indices, guess, 30);
    if (refined.cost < best.cost) best = refined;
  }
  if (!std::isfinite(best.cost)) return std::nullopt;
  if (n > candidate_indices.size()) {
    const RefinedCylinder refined =
        refineCylinder(input.points, strideSubsample(n, kMaxRefinePoints), best.cylinder, 10);
    if (std::isfinite(refined.cost)) best = refined;
  }

  Surface cylinder;
  cylinder.type = SurfaceType::Cylinder;
  cylinder.axis = best.cylinder.axis.normalized();
  cylinder.radius = best.cylinder.radius;
  cylinder.location = best.cylinder.point + cylinder.axis * cylinder.axis.dot(centroid - best.cylinder.point);
  if (!cylinder.axis.allFinite() || !cylinder.location.allFinite() || !(cylinder.radius > 1e-12) ||
      cylinder.radius > kMaxPrimitiveSize)
    return std::nullopt;
  cylinder.x_direction = cylinder.location - centroid;  // the patch's side is at u = pi
  orthonormalizeFrame(cylinder);
  return cylinder;
}

}  // namespace nvd::fit
