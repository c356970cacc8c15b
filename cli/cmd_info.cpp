// `nvd info INPUT`: says what a file is (kind, format, counts, bounding box, normals) and
// whether it passes the input checks every command applies. A file that cannot be read, or
// fails the checks, ends with the usual one-line error and exit status 1.
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "cli/command.h"
#include "core/error.h"
#include "io/grid_npy.h"
#include "io/input_file.h"
#include "io/npy.h"
#include "io/ply.h"
#include "io/readers.h"
#include "io/stl.h"
#include "io/validate.h"

namespace {

using namespace nvd;

const char* plyEncodingName(io::PlyEncoding e) {
  switch (e) {
    case io::PlyEncoding::Ascii: return "PLY ascii";
    case io::PlyEncoding::BinaryLittleEndian: return "PLY binary little endian";
    case io::PlyEncoding::BinaryBigEndian: return "PLY binary big endian";
  }
  return "PLY";
}

std::string formatName(const std::string& path) {
  const std::string ext = io::fileExtension(path);
  if (ext == ".ply") return plyEncodingName(io::readPlyHeaderInfo(path).encoding);
  if (ext == ".xyz") return "XYZ text";
  if (ext == ".pts") return "PTS text";
  if (ext == ".obj") return "Wavefront OBJ";
  if (ext == ".off") return "OFF";
  if (ext == ".npy") return "NumPy npy";
  if (ext == ".stl") return io::stlIsAscii(path) ? "STL ascii" : "STL binary";
  return ext;
}

void printExtent(const std::vector<Vec3f>& points) {
  const io::ShapeExtent e = io::measureExtent(points);
  if (e.box.empty()) return;
  std::printf("bbox min:   %.6g %.6g %.6g\n", e.box.min.x(), e.box.min.y(), e.box.min.z());
  std::printf("bbox max:   %.6g %.6g %.6g\n", e.box.max.x(), e.box.max.y(), e.box.max.z());
  std::printf("bbox size:  %.6g %.6g %.6g (diagonal %.6g)\n", e.box.max.x() - e.box.min.x(),
              e.box.max.y() - e.box.min.y(), e.box.max.z() - e.box.min.z(), e.diagonal());
  std::printf("PCA spread: %.6g %.6g %.6g (principal standard deviations)\n", e.spread[0], e.spread[1],
              e.spread[2]);
}

void describe(const std::string& path) {
  const io::InputKind kind = io::detectInputKind(path);
  std::printf("file:       %s\n", path.c_str());
  std::printf("format:     %s\n", formatName(path).c_str());
  std::printf("kind:       %s\n", io::inputKindName(kind));
  if (kind == io::InputKind::PointCloud) {
    PointCloud cloud;
    if (io::fileExtension(path) == ".ply") {
      io::PlyPoints ply = io::readPlyPoints(path);
      std::string extras;
      for (const auto& [name, values] : ply.int_props) extras += " " + name;
      cloud.points = std::move(ply.points);
      cloud.normals = std::move(ply.normals);
      if (!extras.empty()) std::printf("int props: %s\n", extras.c_str());
    } else {
      cloud = io::readPointCloud(path);
    }
    std::printf("points:     %zu\n", cloud.points.size());
    std::printf("normals:    %s\n", cloud.hasNormals() ? "yes" : "no");
    printExtent(cloud.points);
    io::validatePointCloud(cloud, path);
  } else if (kind == io::InputKind::Mesh) {
    const TriangleMesh mesh = io::readMesh(path);
    std::printf("vertices:   %zu\n", mesh.vertices.size());
    std::printf("triangles:  %zu\n", mesh.triangles.size());
    printExtent(mesh.vertices);
    io::validateMesh(mesh, path);
  } else {
    const io::NpyArray array = io::readNpy(path);
    std::string shape;
    for (size_t d : array.shape) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    std::printf("dtype:      %s\n", array.dtype.c_str());
    std::printf("shape:      (%s)\n", shape.c_str());
    if (array.dtype == "<f4") {
      const UdfGrid grid = io::readUdfNpy(path);
      float lo = INFINITY, hi = -INFINITY;
      for (size_t i = 0; i < grid.data.size(); i += size_t(grid.channels)) {
        lo = std::min(lo, grid.data[i]);
        hi = std::max(hi, grid.data[i]);
      }
      std::printf("grid:       unsigned distance field, R=%d, %d channel%s, nodes span [-1,1]^3 (spacing %.6g)\n",
                  grid.resolution, grid.channels, grid.channels == 1 ? "" : "s", gridSpacing(grid.resolution));
      std::printf("distance:   min %.6g, max %.6g\n", lo, hi);
    } else if (array.dtype == "|u1") {
      const BoundaryMask mask = io::readBoundaryMaskNpy(path);
      size_t set = 0;
      for (uint8_t v : mask.data) set += v != 0;
      std::printf("grid:       boundary mask, R=%d, %zu of %zu nodes set\n", mask.resolution, set, mask.data.size());
    } else {
      const LabelGrid labels = io::readLabelGridNpy(path);
      std::set<int32_t> ids(labels.data.begin(), labels.data.end());
      ids.erase(-1);
      std::printf("grid:       label grid, R=%d, %zu distinct cell ids (-1 excluded)\n", labels.resolution, ids.size());
    }
  }
  std::printf("checks:     ok\n");
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe an input file (point cloud, mesh or distance field) and check it");
  auto path = std::make_shared<std::string>();
  cmd->add_option("INPUT", *path, "a .ply .xyz .pts .obj .stl .off or .npy file")->required();
  cmd->callback([path] {
    try {
      describe(*path);
    } catch (...) {
      std::fflush(stdout);  // what was found so far precedes the error line
      throw;
    }
  });
});

}  // namespace
