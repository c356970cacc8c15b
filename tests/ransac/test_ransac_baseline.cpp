// End-to-end checks of nvd-ransac on two hand-sampled parts, a 2 x 1 x 0.5 box and a capped
// cylinder (r 0.3, h 2), plus the closed-form projections the surface samples rely on.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "bench/ransac/ransac_shape.h"
#include "eval/evaluation_layout.h"
#include "io/ply.h"

namespace fs = std::filesystem;

namespace nvd::ransac {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CommandResult runCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Area-uniform samples with exact outward normals on the six faces of [0,2]x[0,1]x[0,0.5].
io::PlyPoints boxPoints(size_t count, uint32_t seed) {
  const Vec3d size(2.0, 1.0, 0.5);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double areas[3] = {size.y() * size.z(), size.x() * size.z(), size.x() * size.y()};
  const double total = 2.0 * (areas[0] + areas[1] + areas[2]);
  io::PlyPoints ply;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const size_t n = size_t(double(count) * areas[axis] / total);
      for (size_t i = 0; i < n; ++i) {
        Vec3d p(unit(rng) * size.x(), unit(rng) * size.y(), unit(rng) * size.z());
        p[axis] = side * size[axis];
        Vec3f normal = Vec3f::Zero();
        normal[axis] = side ? 1.0f : -1.0f;
        ply.points.push_back(p.cast<float>());
        ply.normals.push_back(normal);
      }
    }
  return ply;
}

// Cylinder around the axis x=1, y=0 (z from -1 to 1), radius 0.3, with or without its caps.
io::PlyPoints cylinderPoints(size_t count, uint32_t seed, bool caps = true) {
  const double radius = 0.3, height = 2.0;
  const double side_area = 2 * kPi * radius * height, cap_area = kPi * radius * radius;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  io::PlyPoints ply;
  const size_t side_count = caps ? size_t(double(count) * side_area / (side_area + 2 * cap_area)) : count;
  for (size_t i = 0; i < count; ++i) {
    const double angle = 2 * kPi * unit(rng);
    const Vec3d radial(std::cos(angle), std::sin(angle), 0.0);
    if (i < side_count) {
      ply.points.push_back((Vec3d(1, 0, height * (unit(rng) - 0.5)) + radius * radial).cast<float>());
      ply.normals.push_back(radial.cast<float>());
    } else {
      const double top = (i % 2) ? 1.0 : -1.0;
      ply.points.push_back((Vec3d(1, 0, top) + radius * std::sqrt(unit(rng)) * radial).cast<float>());
      ply.normals.push_back(Vec3f(0, 0, float(top)));
    }
  }
  return ply;
}

class RansacBaseline : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("nvd_ransac_test_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Runs nvd-ransac on `points` and returns its shapes.json.
  nlohmann::json detect(const io::PlyPoints& points, const std::string& name, const std::string& params,
                        int seed) {
    const fs::path input = root_ / (name + ".ply");
    io::writePlyPoints(input.string(), points);
    const fs::path out = root_ / (name + "_" + params + "_" + std::to_string(seed));
    const CommandResult run = runCommand(std::string(NVD_RANSAC_EXE) + " " + input.string() + " -o " + out.string() +
                                         " --params " + params + " --seed " + std::to_string(seed) + " -q");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    last_output_ = out;
    return nlohmann::json::parse(readFile(out / "shapes.json"));
  }

  fs::path root_;
  fs::path last_output_;
};

TEST_F(RansacBaseline, TunedFindsTheSixPlanesOfABox) {
  const nlohmann::json result = detect(boxPoints(6000, 11), "box", "tuned", 5);
  // The input frame is the box's own: its bbox diagonal is sqrt(5.25), so the canonical
  // epsilon 0.001 is 0.001 * sqrt(5.25) / 1.6 here.
  const double epsilon = 0.001 * std::sqrt(5.25) / 1.6;
  EXPECT_NEAR(result["canonical_parameters"]["epsilon"].get<double>(), 0.001, 1e-12);
  ASSERT_EQ(result["shapes"].size(), 6u) << result.dump(1);
  const Vec3d size(2.0, 1.0, 0.5);
  bool face_found[3][2] = {};
  for (const auto& shape : result["shapes"]) {
    ASSERT_EQ(shape["type"], "plane");
    const Vec3d normal(shape["normal"][0], shape["normal"][1], shape["normal"][2]);
    const Vec3d point(shape["point"][0], shape["point"][1], shape["point"][2]);
    int axis;
    normal.cwiseAbs().maxCoeff(&axis);
    EXPECT_GT(std::abs(normal[axis]), 1.0 - 1e-6);
    const double offset = point[axis];
    const int side = offset > 0.5 * size[axis] ? 1 : 0;
    EXPECT_NEAR(offset, side * size[axis], epsilon);
    EXPECT_FALSE(face_found[axis][side]) << "face found twice: axis " << axis << " side " << side;
    face_found[axis][side] = true;
  }
  EXPECT_EQ(result["unassigned_points"], 0);
  EXPECT_EQ(result["unprojected_points"], 0);

  // RANSAC predicts surfaces only: the layout holds six planar patches, no curves or vertices.
  const eval::EvaluationLayout layout = eval::readEvaluationLayout(last_output_.string());
  EXPECT_TRUE(layout.vertices.empty());
  EXPECT_TRUE(layout.curves.empty());
  EXPECT_TRUE(layout.fe.empty());
  EXPECT_TRUE(layout.ev.empty());
  ASSERT_EQ(layout.surfaces.size(), 6u);
  size_t samples = 0;
  for (size_t s = 0; s < 6; ++s) {
    const auto& shape = result["shapes"][s];
    const Vec3d normal(shape["normal"][0], shape["normal"][1], shape["normal"][2]);
    const Vec3d point(shape["point"][0], shape["point"][1], shape["point"][2]);
    EXPECT_EQ(layout.surfaces[s].size(), shape["points"].get<size_t>());
    for (const Vec3f& q : layout.surfaces[s]) EXPECT_LT(std::abs((q.cast<double>() - point).dot(normal)), 1e-5);
    samples += layout.surfaces[s].size();
  }
  EXPECT_EQ(samples, result["points"].get<size_t>());
}

TEST_F(RansacBaseline, SameSeedSameOutput) {
  const io::PlyPoints cylinder = cylinderPoints(4000, 3);
  detect(cylinder, "cylinder", "tuned", 9);
  const std::string first = readFile(last_output_ / "surfaces.ply");
  fs::rename(last_output_, root_ / "first");
  detect(cylinder, "cylinder", "tuned", 9);
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, readFile(last_output_ / "surfaces.ply"));
}

TEST_F(RansacBaseline, TunedFindsTheCylinderOfACappedCylinder) {
  const nlohmann::json result = detect(cylinderPoints(6000, 4), "cylinder", "tuned", 5);
  const double epsilon = 0.001 * std::sqrt(0.36 + 0.36 + 4.0) / 1.6;
  int cylinders = 0, planes = 0;
  for (const auto& shape : result["shapes"]) {
    if (shape["type"] == "plane") ++planes;
    if (shape["type"] != "cylinder") continue;
    ++cylinders;
    const Vec3d axis(shape["axis"][0], shape["axis"][1], shape["axis"][2]);
    const Vec3d on_axis(shape["axis_point"][0], shape["axis_point"][1], shape["axis_point"][2]);
    EXPECT_GT(std::abs(axis.z()), 1.0 - 1e-4);
    // Distance from the true axis point (1, 0, z) to the detected axis line.
    const Vec3d offset = Vec3d(1, 0, on_axis.z()) - on_axis;
    EXPECT_LT((offset - offset.dot(axis) * axis).norm(), epsilon);
    EXPECT_NEAR(shape["radius"].get<double>(), 0.3, epsilon);
    EXPECT_GT(shape["points"].get<int>(), 5000);
  }
  EXPECT_EQ(cylinders, 1) << result.dump(1);
  EXPECT_EQ(planes, 2) << result.dump(1);
}

TEST_F(RansacBaseline, EstimatesNormalsWhenTheInputHasNone) {
  // The open tube: jet normals are accurate away from sharp edges (with the caps, CGAL
  // prefers a large torus over the blurred rims).
  io::PlyPoints points = cylinderPoints(4000, 8, false);
  points.normals.clear();
  const nlohmann::json result = detect(points, "bare", "tuned", 5);
  EXPECT_EQ(result["normals"], "estimated (CGAL jet, k=18, unoriented)");
  size_t largest = 0;
  std::string largest_type;
  for (const auto& shape : result["shapes"])
    if (shape["points"].get<size_t>() > largest) {
      largest = shape["points"].get<size_t>();
      largest_type = shape["type"];
    }
  EXPECT_EQ(largest_type, "cylinder");
}

TEST_F(RansacBaseline, BadInputIsOneLineErrorAndNonZeroExit) {
  const std::string exe = NVD_RANSAC_EXE;
  const CommandResult missing = runCommand(exe + " " + (root_ / "absent.ply").string() + " -o " +
                                           (root_ / "out").string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_EQ(missing.output.rfind("nvd-ransac: error: ", 0), 0u) << missing.output;
  EXPECT_EQ(std::count(missing.output.begin(), missing.output.end(), '\n'), 1) << missing.output;

  std::ofstream(root_ / "junk.ply") << "not a ply file\n";
  const CommandResult junk = runCommand(exe + " " + (root_ / "junk.ply").string() + " -o " + (root_ / "out").string());
  EXPECT_NE(junk.exit_code, 0);
  EXPECT_EQ(junk.output.rfind("nvd-ransac: error: ", 0), 0u) << junk.output;

  io::PlyPoints few;
  for (int i = 0; i < 5; ++i) few.points.push_back(Vec3f(float(i), 0, 0));
  io::writePlyPoints((root_ / "few.ply").string(), few);
  const CommandResult tiny = runCommand(exe + " " + (root_ / "few.ply").string() + " -o " + (root_ / "out").string());
  EXPECT_NE(tiny.exit_code, 0);
  EXPECT_EQ(tiny.output.rfind("nvd-ransac: error: ", 0), 0u) << tiny.output;

  const CommandResult params =
      runCommand(exe + " " + (root_ / "few.ply").string() + " -o " + (root_ / "out").string() + " --params fast");
  EXPECT_NE(params.exit_code, 0);
  EXPECT_FALSE(fs::exists(root_ / "out"));
}

TEST(RansacProjection, ClosestPointsOnTheFiveSurfaces) {
  const Vec3d p(0.3, 0.4, 2.0);
  RansacShape plane;
  plane.type = ShapeType::Plane;
  plane.location = Vec3d(0, 0, 1);
  plane.axis = Vec3d::UnitZ();
  EXPECT_TRUE(projectOntoShape(plane, p).isApprox(Vec3d(0.3, 0.4, 1.0)));

  RansacShape cylinder = plane;
  cylinder.type = ShapeType::Cylinder;
  cylinder.radius = 1.0;  // p is 0.5 from the axis, direction (0.6, 0.8)
  EXPECT_TRUE(projectOntoShape(cylinder, p).isApprox(Vec3d(0.6, 0.8, 2.0)));

  RansacShape sphere = plane;
  sphere.type = ShapeType::Sphere;
  sphere.location = Vec3d(0.3, 0.4, 0.0);
  sphere.radius = 0.5;
  EXPECT_TRUE(projectOntoShape(sphere, p).isApprox(Vec3d(0.3, 0.4, 0.5)));

  // 45-degree cone with apex at the origin opening along +z: the generator through (0.6,0.8)
  // direction is g = (0.6, 0.8, 1)/sqrt(2); the foot of p is ((p.g) g).
  RansacShape cone = plane;
  cone.type = ShapeType::Cone;
  cone.location = Vec3d::Zero();
  cone.half_angle = kPi / 4;
  const Vec3d g = Vec3d(0.6, 0.8, 1.0) / std::sqrt(2.0);
  EXPECT_TRUE(projectOntoShape(cone, p).isApprox(p.dot(g) * g));
  EXPECT_NEAR(distanceToShape(cone, p), (2.0 - 0.5) / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(projectOntoShape(cone, Vec3d(0, 0, -1)).isApprox(Vec3d::Zero()));  // far nappe -> apex

  // Torus R=1, r=0.25 around z: p's tube centre is (0.6, 0.8, 0), p - centre = (-0.3,-0.4,2).
  RansacShape torus = plane;
  torus.type = ShapeType::Torus;
  torus.location = Vec3d::Zero();
  torus.radius = 1.0;
  torus.minor_radius = 0.25;
  const Vec3d centre(0.6, 0.8, 0.0);
  EXPECT_TRUE(projectOntoShape(torus, p).isApprox(centre + 0.25 * (p - centre).normalized()));
}

TEST(RansacProjection, ShapesMapToTheUserFrame) {
  CanonicalFrame frame;
  frame.center = Vec3d(1, 2, 3);
  frame.scale = 4.0;
  RansacShape sphere;
  sphere.type = ShapeType::Sphere;
  sphere.location = Vec3d(0.4, 0, 0);
  sphere.radius = 0.2;
  const RansacShape user = shapeToUser(sphere, frame);
  EXPECT_TRUE(user.location.isApprox(Vec3d(1.1, 2, 3)));
  EXPECT_DOUBLE_EQ(user.radius, 0.05);
}

}  // namespace
}  // namespace nvd::ransac
