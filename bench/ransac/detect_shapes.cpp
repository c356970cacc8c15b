#include "bench/ransac/detect_shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/version.h>

#include <chrono>
#include <cmath>
#include <utility>

#include "core/error.h"

namespace nvd::ransac {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using PointWithNormal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
using PointRange = std::vector<PointWithNormal>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;
using Traits = CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, PointRange, PointMap, NormalMap>;
using Ransac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using Plane = CGAL::Shape_detection::Plane<Traits>;
using Cylinder = CGAL::Shape_detection::Cylinder<Traits>;
using Cone = CGAL::Shape_detection::Cone<Traits>;
using Sphere = CGAL::Shape_detection::Sphere<Traits>;
using Torus = CGAL::Shape_detection::Torus<Traits>;

constexpr unsigned kSpacingNeighbours = 6;

Vec3d toEigen(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }
Vec3d toEigen(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Typed parameters out of CGAL's shape classes. Plane: CGAL stores n·x + d = 0.
RansacShape copyShape(const CGAL::Shape_detection::Shape_base<Traits>& shape) {
  RansacShape out;
  if (const auto* plane = dynamic_cast<const Plane*>(&shape)) {
    const Vec3d n = toEigen(plane->plane_normal());
    const double length = n.norm();
    out.type = ShapeType::Plane;
    out.axis = n / length;
    out.location = -(plane->d() / length) * out.axis;
  } else if (const auto* cylinder = dynamic_cast<const Cylinder*>(&shape)) {
    out.type = ShapeType::Cylinder;
    out.location = toEigen(cylinder->axis().point(0));
    out.axis = toEigen(cylinder->axis().to_vector()).normalized();
    out.radius = cylinder->radius();
  } else if (const auto* cone = dynamic_cast<const Cone*>(&shape)) {
    out.type = ShapeType::Cone;
    out.location = toEigen(cone->apex());
    out.axis = toEigen(cone->axis()).normalized();
    out.half_angle = cone->angle();
  } else if (const auto* sphere = dynamic_cast<const Sphere*>(&shape)) {
    out.type = ShapeType::Sphere;
    out.location = toEigen(sphere->center());
    out.radius = sphere->radius();
  } else if (const auto* torus = dynamic_cast<const Torus*>(&shape)) {
    out.type = ShapeType::Torus;
    out.location = toEigen(torus->center());
    out.axis = toEigen(torus->axis()).normalized();
    out.radius = torus->major_radius();
    out.minor_radius = torus->minor_radius();
  } else {
    throw Error("CGAL Efficient RANSAC returned a shape of unknown type");
  }
  out.assigned.assign(shape.indices_of_assigned_points().begin(), shape.indices_of_assigned_points().end());
  return out;
}

}  // namespace

RansacResult detectShapes(const std::vector<Vec3d>& points, const std::vector<Vec3d>& normals,
                          const RansacSettings& settings, uint32_t seed, const std::string& source) {
  // jet fitting needs its 18 neighbours; fewer points cannot hold a shape of >= 10 points anyway.
  if (points.size() <= kNormalNeighbours)
    throw Error(source + ": " + std::to_string(points.size()) + " points, need more than " +
                std::to_string(kNormalNeighbours));
  if (!normals.empty() && normals.size() != points.size())
    throw Error(source + ": " + std::to_string(normals.size()) + " normals for " + std::to_string(points.size()) +
                " points");

  RansacResult result;
  result.method = "CGAL " CGAL_VERSION_STR " Efficient RANSAC";
  PointRange range(points.size());
  BoundingBox box;
  for (size_t i = 0; i < points.size(); ++i) {
    range[i].first = Kernel::Point_3(points[i].x(), points[i].y(), points[i].z());
    box.extend(points[i]);
  }

  const auto normal_start = std::chrono::steady_clock::now();
  if (normals.empty()) {
    CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
        range, kNormalNeighbours, CGAL::parameters::point_map(PointMap()).normal_map(NormalMap()));
    result.normals_estimated = true;
  } else {
    for (size_t i = 0; i < points.size(); ++i)
      range[i].second = Kernel::Vector_3(normals[i].x(), normals[i].y(), normals[i].z());
  }
  result.normal_seconds = secondsSince(normal_start);

  result.mean_spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(
      range, kSpacingNeighbours, CGAL::parameters::point_map(PointMap()));
  result.parameters = resolveParameters(settings, points.size(), box.diagonal(), result.mean_spacing);

  const auto detect_start = std::chrono::steady_clock::now();
  CGAL::get_default_random() = CGAL::Random(seed);
  Ransac ransac;
  ransac.set_input(range);
  ransac.add_shape_factory<Plane>();
  ransac.add_shape_factory<Cylinder>();
  ransac.add_shape_factory<Cone>();
  ransac.add_shape_factory<Sphere>();
  ransac.add_shape_factory<Torus>();

  Ransac::Parameters parameters;
  parameters.probability = result.parameters.probability;
  parameters.min_points = result.parameters.min_points;
  parameters.epsilon = result.parameters.epsilon;
  parameters.normal_threshold = result.parameters.normal_threshold;
  parameters.cluster_epsilon = result.parameters.cluster_epsilon;
  ransac.detect(parameters);
  result.detect_seconds = secondsSince(detect_start);

  for (const auto& shape : ransac.shapes()) result.shapes.push_back(copyShape(*shape));
  result.points.reserve(range.size());
  for (const PointWithNormal& p : range) result.points.push_back(toEigen(p.first));
  result.unassigned = ransac.number_of_unassigned_points();
  return result;
}

}  // namespace nvd::ransac
