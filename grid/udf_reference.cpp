// CPU references of grid/udf.h: the same definitions as the GPU passes, evaluated exactly at
// every node (no far-field shortcut), with a kd-tree for points (grid/point_udf_nodes.h, which
// also evaluates any box of nodes) and brute force for meshes.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/closest_point_on_triangle.h"
#include "core/error.h"
#include "core/kd_tree.h"
#include "grid/point_udf_nodes.h"
#include "grid/udf.h"
#include "grid/udf_kernels.h"

namespace nvd::grid {

namespace {

Vec3f nodePosition(int i, int j, int k, float spacing) {
  return Vec3f(-1.f + float(i) * spacing, -1.f + float(j) * spacing, -1.f + float(k) * spacing);
}

void store(UdfGrid& grid, int i, int j, int k, float d, const Vec3f& g) {
  grid.at(i, j, k, 0) = d;
  for (int a = 0; a < 3; ++a) grid.at(i, j, k, 1 + a) = g[a];
}

template <class Fn>
void forEachNode(int resolution, Fn fn) {
  tbb::parallel_for(0, resolution, [&](int i) {
    for (int j = 0; j < resolution; ++j)
      for (int k = 0; k < resolution; ++k) fn(i, j, k);
  });
}

void checkInputs(int resolution, size_t count, const char* what) {
  if (resolution < 2 || resolution > 1024)
    throw Error("udf: resolution " + std::to_string(resolution) + " is outside 2..1024");
  if (count == 0) throw Error(std::string("udf: the ") + what + " is empty");
}

}  // namespace

std::vector<PointDisk> computePointDisksReference(const PointCloud& cloud, const UdfOptions& o) {
  if (cloud.size() == 0) throw Error("udf: the point cloud is empty");
  nvd::KdTree tree(cloud.points);
  const int k = std::clamp(o.neighbours, 1, 32);
  const bool with_normals = o.use_input_normals && cloud.hasNormals();
  std::vector<PointDisk> disks(cloud.size());
  tbb::parallel_for(size_t(0), cloud.size(), [&](size_t i) {
    const Vec3f p = cloud.points[i];
    const auto nn = tree.nearestK(p, k, int(i));
    PointDisk& d = disks[i];
    d.centre = p;
    d.radius = nn.empty() ? 0.f : o.disk_radius_scale * std::sqrt(nn.back().first);
    if (with_normals) {
      const float len = cloud.normals[i].norm();
      d.normal = len > 0.f ? Vec3f(cloud.normals[i] / len) : Vec3f(0.f, 0.f, 1.f);
      return;
    }
    Vec3f mean = p;
    for (const auto& e : nn) mean += cloud.points[e.second];
    mean /= float(nn.size() + 1);
    Vec3f v = p - mean;
    float c00 = v.x() * v.x(), c01 = v.x() * v.y(), c02 = v.x() * v.z(), c11 = v.y() * v.y(), c12 = v.y() * v.z(),
          c22 = v.z() * v.z();
    for (const auto& e : nn) {
      v = cloud.points[e.second] - mean;
      c00 += v.x() * v.x(); c01 += v.x() * v.y(); c02 += v.x() * v.z();
      c11 += v.y() * v.y(); c12 += v.y() * v.z(); c22 += v.z() * v.z();
    }
    d.normal = smallestEigenvector(c00, c01, c02, c11, c12, c22);
  });
  return disks;
}

UdfGrid computePointUdfReference(const PointCloud& cloud, int resolution, const UdfOptions& o) {
  checkInputs(resolution, cloud.size(), "point cloud");
  return PointUdfNodes(cloud, resolution, o).box(NodeBox::wholeGrid(resolution));
}

UdfGrid computeMeshUdfReference(const TriangleMesh& mesh, int resolution) {
  checkInputs(resolution, mesh.triangles.size(), "mesh");
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || size_t(t[c]) >= mesh.vertices.size()) throw Error("udf: a triangle has a vertex index out of range");
  const float spacing = float(gridSpacing(resolution));
  UdfGrid grid(resolution, 4);
  forEachNode(resolution, [&](int i, int j, int k) {
    const Vec3f x = nodePosition(i, j, k, spacing);
    float best2 = 1e30f;
    size_t best = 0;
    Vec3f best_q = x;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const Vec3f q = closestPointOnTriangle(x, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]).point;
      const float e2 = (q - x).squaredNorm();
      if (e2 < best2) {
        best2 = e2;
        best = t;
        best_q = q;
      }
    }
    const float d = std::sqrt(best2);
    Vec3f g;
    if (d > 0.f) {
      g = (best_q - x) / d;
    } else {
      const auto& tri = mesh.triangles[best];
      const Vec3f n = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
      g = n.norm() > 0.f ? Vec3f(-n.normalized()) : Vec3f(0.f, 0.f, -1.f);
    }
    store(grid, i, j, k, d, g);
  });
  return grid;
}

}  // namespace nvd::grid
