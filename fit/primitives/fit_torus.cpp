// Torus fit.
//
// Every normal line of a torus meets its axis (the normal lies in the meridian plane and
// points at the tube's core circle, whose centre line is the axis). In Plücker coordinates
// a line is (d, m = c x d) and two lines meet exactly when d1.m2 + d2.m1 = 0, which is
// linear in the unknown axis (d, m) for each normal line (n_i, p_i x n_i): the axis is
// the least eigenvector of a 6x6 sum of outer products (independent of the normals' signs;
// points centred and scaled so both halves weigh alike). The Plücker constraint d.m = 0
// is not imposed; the axis point d x m / |d|^2 ignores the part of m that violates it.
// Noise mixes nearly equal eigenvalues (a patch short along u also nearly has its normal
// lines meet the local tangent of the core circle), so the 3 least eigenvectors and the
// best of a lattice of their unit combinations (scored as below) are all candidates; the
// lines at infinity (d ~ 0) are skipped.
// Given the axis, the points' meridian coordinates (rho from the axis, h along it) lie on
// the meridian circle about (R, h0) of radius r: a 2-D algebraic circle fit gives R, r and
// the centre's height, and its RMS distance scores the axis. Each candidate axis is first
// polished alone (Levenberg-Marquardt over its 4 degrees of freedom with the circle
// re-fitted for each, so that a still-tilted axis is less prone to collapse into a
// sphere-like R ~ 0 torus), then refined by Levenberg-Marquardt on a subsample over all
// 7 parameters (two axis tilts, the centre's 3 offsets, R, r) with residual
// |(rho - |R|, h)| - r, the distance to the tube (R's sign is immaterial: the meridian
// circles at +R and -R are the same torus); the best one is refined on (an even
// subsample of) all points. Without normals, PCA normals of many (48) neighbours: at
// the noise of real scans they are far better than those of a tight neighbourhood, and a
// torus' normals vary slowly.
#include "fit/primitives/fit_torus.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/primitives/axial_refinement.h"
#include "fit/primitives/centroid.h"
#include "fit/primitives/fit_cylinder.h"
#include "fit/primitives/fit_plane.h"
#include "fit/primitives/fit_tolerances.h"
#include "fit/primitives/levenberg_marquardt.h"

namespace nvd::fit {
namespace {

constexpr size_t kMinPoints = 10;
constexpr size_t kMaxInitPoints = 300;
constexpr size_t kMaxNormalCloudPoints = 2048;
constexpr int kNormalNeighbours = 48;  // large: noise, not curvature, dominates PCA normals
constexpr int kRefinedCandidates = 1;  // lattice axes refined besides the 3 eigenvectors
constexpr size_t kMaxCandidatePoints = 256;
constexpr size_t kMaxRefinePoints = 8192;
constexpr int kAxisCombinations = 32;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct TorusGuess {
  Vec3d centre = Vec3d::Zero();
  Vec3d axis = Vec3d::UnitZ();
  double major = 0, minor = 0;
};

std::optional<std::pair<double, TorusGuess>> meridianCircleGuess(const std::vector<Vec3d>& points,
                                                                 const Vec3d& axis_point, const Vec3d& axis) {
  std::vector<Eigen::Vector2d> meridian;  // (rho, h)
  meridian.reserve(points.size());
  for (const Vec3d& p : points) {
    const Vec3d d = p - axis_point;
    const double h = axis.dot(d);
    meridian.emplace_back((d - h * axis).norm(), h);
  }
  const auto circle = fitPlanarCircleAlgebraic(meridian, kMaxPrimitiveSize);
  if (!circle) return std::nullopt;
  TorusGuess guess;
  guess.axis = axis;
  guess.centre = axis_point + circle->centre.y() * axis;
  guess.major = std::abs(circle->centre.x());
  guess.minor = circle->radius;
  return std::make_pair(circle->rms_distance, guess);
}

// Polishes the axis alone: Levenberg-Marquardt over its two tilts and two offsets, with
// R, r and the centre's height re-solved for every axis by the meridian circle fit
// (variable projection). Unlike the joint fit it cannot trade the tube for a sphere-like
// torus (R ~ 0, r large) while the axis is still off.
std::optional<TorusGuess> polishAxis(const std::vector<Vec3d>& points, const TorusGuess& guess) {
  const TiltedAxis start(guess.axis, guess.centre);
  std::vector<Eigen::Vector2d> meridian(points.size());
  const auto circleFor = [&](const Eigen::VectorXd& params) {
    const Vec3d axis = start.axis(params), point = start.point(params);
    for (size_t i = 0; i < points.size(); ++i) {
      const AxialCoordinates c = axialCoordinates(points[i] - point, axis);
      meridian[i] = Eigen::Vector2d(c.radial, c.height);
    }
    return fitPlanarCircleAlgebraic(meridian, kMaxPrimitiveSize);
  };
  const auto residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const auto circle = circleFor(params);
    if (!circle) {
      r.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    for (size_t i = 0; i < points.size(); ++i)
      r[Eigen::Index(i)] = (meridian[i] - circle->centre).norm() - circle->radius;
  };
  Eigen::VectorXd params = Eigen::VectorXd::Zero(4);
  LmOptions options;
  options.max_iterations = 15;
  options.relative_tolerance = 1e-6;
  levenbergMarquardt(residuals, params, int(points.size()), options);
  const auto circle = circleFor(params);
  if (!params.allFinite() || !circle) return std::nullopt;
  TorusGuess polished;
  polished.axis = start.axis(params);
  polished.centre = start.point(params) + circle->centre.y() * polished.axis;
  polished.major = std::abs(circle->centre.x());
  polished.minor = circle->radius;
  return polished;
}

struct RefinedTorus {
  TorusGuess torus;
  double cost = kInfinity;  // mean squared residual
};

RefinedTorus refineTorus(const std::vector<Vec3d>& points, const std::vector<size_t>& indices, const TorusGuess& guess,
                         int max_iterations) {
  // The centre also slides along the axis (params[4]): unlike a cylinder's, it is a point.
  const TiltedAxis start(guess.axis, guess.centre);
  const auto centreOf = [&](const Eigen::VectorXd& params) -> Vec3d {
    return start.point(params) + params[4] * start.z0;
  };
  const auto residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const Vec3d axis = start.axis(params), centre = centreOf(params);
    const double major = std::abs(params[5]);
    for (size_t i = 0; i < indices.size(); ++i) {
      const AxialCoordinates c = axialCoordinates(points[indices[i]] - centre, axis);
      const double radial = c.radial - major;
      r[Eigen::Index(i)] = std::sqrt(radial * radial + c.height * c.height) - params[6];
    }
  };
  Eigen::VectorXd params(7);
  params << 0, 0, 0, 0, 0, guess.major, guess.minor;
  RefinedTorus refined;
  const double cost = refineMeanSquared(residuals, params, indices.size(), max_iterations);
  if (!std::isfinite(cost)) return refined;
  refined.torus.axis = start.axis(params);
  refined.torus.centre = centreOf(params);
  refined.torus.major = std::abs(params[5]);
  refined.torus.minor = std::abs(params[6]);
  refined.cost = cost;
  return refined;
}

}  // namespace

std::optional<Surface> fitTorus(const FitPoints& input) {
  const size_t n = input.size();
  if (n < kMinPoints) return std::nullopt;
  const Vec3d centroid = centroidOf(input.points);
  if (!centroid.allFinite()) return std::nullopt;

  std::vector<Vec3d> init_points, init_normals;
  const std::vector<size_t> init_indices = strideSubsample(n, kMaxInitPoints);
  for (size_t i : init_indices) init_points.push_back(input.points[i]);
  if (input.hasNormals()) {
    for (size_t i : init_indices) init_normals.push_back(input.normals[i]);
  } else {
    std::vector<Vec3d> cloud;
    for (size_t i : strideSubsample(n, kMaxNormalCloudPoints)) cloud.push_back(input.points[i]);
    init_normals = estimatePcaNormals(cloud, init_points, kNormalNeighbours);
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3d& p : init_points) covariance += (p - centroid) * (p - centroid).transpose();
  covariance /= double(init_points.size());
  const Eigen::Vector3d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(spread[2] > 1e-20) || !(spread[1] > 1e-8 * spread[2])) return std::nullopt;
  const double scale = std::sqrt(spread.sum());

  // The line meeting all normal lines, in centred unit-RMS coordinates.
  Eigen::Matrix<double, 6, 6> incidence = Eigen::Matrix<double, 6, 6>::Zero();
  size_t valid_normals = 0;
  for (size_t i = 0; i < init_points.size(); ++i) {
    const Vec3d& normal = init_normals[i];
    if (!normal.allFinite() || normal.squaredNorm() < 0.25) continue;
    const Vec3d unit_normal = normal.normalized();
    Eigen::Matrix<double, 6, 1> row;
    row << ((init_points[i] - centroid) / scale).cross(unit_normal), unit_normal;
    incidence += row * row.transpose();
    ++valid_normals;
  }
  if (valid_normals < kMinPoints) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> lines(incidence);
  if (lines.info() != Eigen::Success) return std::nullopt;
  // Candidate axes: unit combinations of the least eigenvectors (noise mixes nearly equal
  // ones), scored by how well the points' meridian coordinates fit a circle.
  std::vector<std::pair<double, TorusGuess>> scored;
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  const auto addAxis = [&](const Eigen::Matrix<double, 6, 1>& line) {
    const Vec3d direction = line.head<3>(), moment = line.tail<3>();
    if (direction.norm() < 0.2) return;  // (nearly) a line at infinity
    const Vec3d axis = direction.normalized();
    const Vec3d axis_point = centroid + scale * axis.cross(moment / direction.norm());
    if (const auto guess = meridianCircleGuess(init_points, axis_point, axis)) scored.push_back(*guess);
  };
  for (int i = 0; i < kAxisCombinations; ++i) {
    // A Fibonacci lattice on the hemisphere of weights of the three least eigenvectors.
    const double w0 = 1.0 - (i + 0.5) / kAxisCombinations, ring = std::sqrt(1.0 - w0 * w0);
    const double phi = golden_angle * i;
    addAxis(w0 * lines.eigenvectors().col(0) + ring * std::cos(phi) * lines.eigenvectors().col(1) +
            ring * std::sin(phi) * lines.eigenvectors().col(2));
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<TorusGuess> guesses;
  const auto addGuess = [&](const TorusGuess& guess) {
    for (const TorusGuess& kept : guesses)
      if (std::abs(kept.axis.dot(guess.axis)) > std::cos(0.05) && (kept.centre - guess.centre).norm() < 0.05 * scale)
        return;
    guesses.push_back(guess);
  };
  for (const auto& [rms, guess] : scored) {
    if (int(guesses.size()) >= kRefinedCandidates) break;
    addGuess(guess);
  }
  scored.clear();
  for (int k = 0; k < 3; ++k) addAxis(lines.eigenvectors().col(k));
  for (const auto& [rms, guess] : scored) addGuess(guess);
  if (guesses.empty()) return std::nullopt;

  RefinedTorus best;
  const std::vector<size_t> candidate_indices = strideSubsample(n, kMaxCandidatePoints);
  for (TorusGuess guess : guesses) {
    if (const auto polished = polishAxis(init_points, guess)) guess = *polished;
    const RefinedTorus refined = refineTorus(input.points, candidate_indices, guess, 30);
    if (refined.cost < best.cost) best = refined;
  }
  if (!std::isfinite(best.cost)) return std::nullopt;
  if (n > candidate_indices.size()) {
    const RefinedTorus refined = refineTorus(input.points, strideSubsample(n, kMaxRefinePoints), best.torus, 6);
    if (std::isfinite(refined.cost)) best = refined;
  }

  Surface torus;
  torus.type = SurfaceType::Torus;
  torus.location = best.torus.centre;
  torus.axis = best.torus.axis.normalized();
  torus.radius = best.torus.major;
  torus.minor_radius = best.torus.minor;
  if (!torus.location.allFinite() || !torus.axis.allFinite() || torus.location.norm() > kMaxPrimitiveSize ||
      !(torus.radius > 1e-9) || !(torus.minor_radius > 1e-9) || torus.radius > kMaxPrimitiveSize ||
      torus.minor_radius > kMaxPrimitiveSize)
    return std::nullopt;
  torus.x_direction = -(centroid - torus.location);  // the patch's side is at u = pi
  orthonormalizeFrame(torus);
  return torus;
}

}  // namespace nvd::fit
