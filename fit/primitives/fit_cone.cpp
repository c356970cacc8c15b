// Cone fit.
//
// Initialisation (on a subsample, signs of normals irrelevant throughout), run with the
// given normals and again with PCA normals of 32 nearest neighbours (noisy given normals
// can mislead the apex), plus one candidate from the cylinder fit of a subsample (right
// for small semi-angles, where the tangent planes barely fix the apex):
//  * apex: every tangent plane n_i.(x - p_i) = 0 of a cone passes through its apex, so the
//    least-squares point of those planes, solving (sum n n^T) x = sum n n^T p, is the apex.
//    Its position across the axis is well determined; along the axis it is poor for a
//    small semi-angle (the planes are then nearly parallel to the axis), so the steps
//    below do not rely on it;
//  * axis, three candidates: (a) the normal of the plane through the unit generator tips
//    g_i = (p_i - apex)/|p_i - apex|, which lie on a circle about the axis (PCA); (b) the
//    direction perpendicular to every n_i x g_i (n_i and g_i span the meridian plane,
//    which contains the axis, so n_i x g_i is the circumferential direction; this stays
//    right when the apex is off along the axis); (c) the direction perpendicular to all
//    normals, exact for a cylinder, i.e. good for small semi-angles;
//  * semi-angle and radius: in meridian coordinates (h along the axis, rho from it) the
//    points lie on a line rho = rho0 + h tan a; a 2-D total-least-squares line gives a,
//    and its sign which way the cone opens.
// Refinement: Levenberg-Marquardt over 6 parameters, the axis' two tilts, the axis point's
// two offsets across the initial axis, the radius rho0 at that point and the semi-angle,
// with residual (rho - rho0) cos a - h sin a, the signed distance to the meridian line.
// This parametrisation stays well conditioned as a -> 0 (where the apex runs off), unlike
// one by the apex. The apex is recovered at the end as the point where the line meets the
// axis.
#include "fit/primitives/fit_cone.h"

#include <Eigen/Dense>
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
constexpr int kNormalNeighbours = 32;  // large: noise, not curvature, dominates PCA normals
constexpr size_t kMaxCandidatePoints = 256;
constexpr size_t kMaxRefinePoints = 8192;
constexpr double kMinSemiAngle = M_PI / 180.0;
constexpr double kMaxSemiAngle = 89.0 * M_PI / 180.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A cone as the LM sees it: a point on the axis, the axis, the radius there and the
// (signed) semi-angle.
struct ConeGuess {
  Vec3d point = Vec3d::Zero();
  Vec3d axis = Vec3d::UnitZ();
  double radius = 0;      // rho0 at `point`
  double semi_angle = 0;  // signed: negative opens towards -axis
};

Vec3d leastEigenvector(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  return eigen.eigenvectors().col(0).normalized();
}

// The meridian line of the points about the axis through `axis_point`, with `point` the
// axis point at the points' mean height.
std::optional<ConeGuess> meridianLineGuess(const std::vector<Vec3d>& points, const Vec3d& axis_point,
                                           const Vec3d& axis) {
  if (!axis.allFinite() || !axis_point.allFinite()) return std::nullopt;
  std::vector<Eigen::Vector2d> meridian;  // (h, rho)
  meridian.reserve(points.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Vec3d& p : points) {
    const Vec3d d = p - axis_point;
    const double h = axis.dot(d);
    meridian.emplace_back(h, (d - h * axis).norm());
    mean += meridian.back();
  }
  mean /= double(points.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& q : meridian) covariance += (q - mean) * (q - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
  Eigen::Vector2d direction = eigen.eigenvectors().col(1);  // (dh, drho) along the line
  if (direction.x() < 0) direction = -direction;
  ConeGuess guess;
  guess.axis = axis;
  guess.point = axis_point + mean.x() * axis;
  guess.radius = mean.y();
  guess.semi_angle = std::atan2(direction.y(), direction.x());
  if (!std::isfinite(guess.semi_angle) || !std::isfinite(guess.radius)) return std::nullopt;
  return guess;
}

struct RefinedCone {
  ConeGuess cone;
  double cost = kInfinity;  // mean squared residual
};

RefinedCone refineCone(const std::vector<Vec3d>& points, const std::vector<size_t>& indices, const ConeGuess& guess,
                       int max_iterations) {
  const TiltedAxis start(guess.axis, guess.point);
  const auto residuals = [&](const Eigen::VectorXd& params, Eigen::VectorXd& r) {
    const Vec3d axis = start.axis(params), point = start.point(params);
    const double cos_a = std::cos(params[5]), sin_a = std::sin(params[5]);
    for (size_t i = 0; i < indices.size(); ++i) {
      const AxialCoordinates c = axialCoordinates(points[indices[i]] - point, axis);
      r[Eigen::Index(i)] = (c.radial - params[4]) * cos_a - c.height * sin_a;
    }
  };
  Eigen::VectorXd params(6);
  params << 0, 0, 0, 0, guess.radius, guess.semi_angle;
  RefinedCone refined;
  const double cost = refineMeanSquared(residuals, params, indices.size(), max_iterations);
  if (!std::isfinite(cost)) return refined;
  refined.cone.axis = start.axis(params);
  refined.cone.point = start.point(params);
  refined.cone.radius = params[4];
  refined.cone.semi_angle = params[5];
  refined.cost = cost;
  return refined;
}

}  // namespace

std::optional<Surface> fitCone(const FitPoints& input) {
  const size_t n = input.size();
  if (n < kMinPoints) return std::nullopt;
  const Vec3d centroid = centroidOf(input.points);
  if (!centroid.allFinite()) return std::nullopt;

  // The initialisation subsample and its normals.
  std::vector<Vec3d> init_points;
  const std::vector<size_t> init_indices = strideSubsample(n, kMaxInitPoints);
  for (size_t i : init_indices) init_points.push_back(input.points[i]);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3d& p : init_points) covariance += (p - centroid) * (p - centroid).transpose();
  const Eigen::Vector3d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(spread[2] > 1e-20) || !(spread[1] > 1e-8 * spread[2])) return std::nullopt;

  std::vector<ConeGuess> guesses;
  const auto addGuessesFrom = [&](const std::vector<Vec3d>& init_normals) {
    Eigen::Matrix3d plane_spread = Eigen::Matrix3d::Zero();
    Vec3d plane_offsets = Vec3d::Zero();
    size_t valid_normals = 0;
    for (size_t i = 0; i < init_points.size(); ++i) {
      const Vec3d& normal = init_normals[i];
      if (!normal.allFinite() || normal.squaredNorm() < 0.25) continue;
      const Eigen::Matrix3d projector = normal * normal.transpose() / normal.squaredNorm();
      plane_spread += projector;
      plane_offsets += projector * (init_points[i] - centroid);
      ++valid_normals;
    }
    if (valid_normals < kMinPoints) return;
    // Apex: least-squares point of the tangent planes (a pseudo-inverse, so an undetermined
    // direction along a near-cylinder's axis stays at the centroid's height).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> planes(plane_spread);
    Vec3d apex_offset = Vec3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double weight = planes.eigenvalues()[k];
      if (weight > 1e-6 * planes.eigenvalues()[2])
        apex_offset += planes.eigenvectors().col(k) * (planes.eigenvectors().col(k).dot(plane_offsets) / weight);
    }
    const Vec3d apex = centroid + apex_offset;

    Eigen::Matrix3d tip_covariance = Eigen::Matrix3d::Zero(), circumferential_spread = Eigen::Matrix3d::Zero();
    Vec3d tip_mean = Vec3d::Zero();
    std::vector<Vec3d> tips;
    for (size_t i = 0; i < init_points.size(); ++i) {
      const Vec3d generator = init_points[i] - apex;
      if (generator.norm() < 1e-12) continue;
      tips.push_back(generator.normalized());
      tip_mean += tips.back();
      const Vec3d& normal = init_normals[i];
      if (!normal.allFinite() || normal.squaredNorm() < 0.25) continue;
      const Vec3d circumferential = normal.cross(tips.back());
      circumferential_spread += circumferential * circumferential.transpose();
    }
    if (tips.size() < kMinPoints) return;
    tip_mean /= double(tips.size());
    for (const Vec3d& tip : tips) tip_covariance += (tip - tip_mean) * (tip - tip_mean).transpose();
    for (const Vec3d& axis :
         {leastEigenvector(tip_covariance), leastEigenvector(circumferential_spread), leastEigenvector(plane_spread)}) {
      if (const auto guess = meridianLineGuess(init_points, apex, axis)) guesses.push_back(*guess);
    }
  };
  // Given normals may be noisy or partly wrong, so PCA normals are tried as well.
  if (input.hasNormals()) {
    std::vector<Vec3d> given;
    for (size_t i : init_indices) given.push_back(input.normals[i]);
    addGuessesFrom(given);
  }
  std::vector<Vec3d> cloud;
  for (size_t i : strideSubsample(n, kMaxNormalCloudPoints)) cloud.push_back(input.points[i]);
  addGuessesFrom(estimatePcaNormals(cloud, init_points, kNormalNeighbours));
  // A cone of small semi-angle is nearly a cylinder, whose fit finds the axis from the
  // points alone even when the tangent planes barely constrain the apex.
  FitPoints cylinder_sample;
  for (size_t i : strideSubsample(n, kMaxCandidatePoints)) cylinder_sample.points.push_back(input.points[i]);
  if (const auto cylinder = fitCylinder(cylinder_sample)) {
    ConeGuess guess;
    guess.point = cylinder->location;
    guess.axis = cylinder->axis;
    guess.radius = cylinder->radius;
    guesses.push_back(guess);
  }
  if (guesses.empty()) return std::nullopt;

  RefinedCone best;
  const std::vector<size_t> candidate_indices = strideSubsample(n, kMaxCandidatePoints);
  for (const ConeGuess& guess : guesses) {
    const RefinedCone refined = refineCone(input.points, candidate_indices, guess, 20);
    if (refined.cost < best.cost) best = refined;
  }
  if (!std::isfinite(best.cost)) return std::nullopt;
  if (n > candidate_indices.size()) {
    const RefinedCone refined = refineCone(input.points, strideSubsample(n, kMaxRefinePoints), best.cone, 6);
    if (std::isfinite(refined.cost)) best = refined;
  }

  // Back to OCC's form: a in (0, pi/2) opening along +axis, apex where the line meets it.
  // The zero set rho = rho0 + h tan a is unchanged by a -> a + pi and by (a, axis) ->
  // (-a, -axis), so rho0 stays.
  Vec3d axis = best.cone.axis.normalized();
  double semi_angle = std::remainder(best.cone.semi_angle, M_PI);  // the residual is odd under a -> a + pi
  if (semi_angle < 0) {
    semi_angle = -semi_angle;
    axis = -axis;
  }
  if (!(semi_angle >= kMinSemiAngle && semi_angle <= kMaxSemiAngle)) return std::nullopt;
  Surface cone;
  cone.type = SurfaceType::Cone;
  cone.axis = axis;
  cone.semi_angle = semi_angle;
  cone.location = best.cone.point - axis * (best.cone.radius / std::tan(semi_angle));
  if (!cone.location.allFinite() || cone.location.norm() > kMaxPrimitiveSize) return std::nullopt;
  cone.x_direction = -(centroid - cone.location);  // the patch's side is at u = pi
  orthonormalizeFrame(cone);
  return cone;
}

}  // namespace nvd::fit
