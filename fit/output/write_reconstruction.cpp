#include "fit/output/write_reconstruction.h"

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "eval/evaluation_layout.h"
#include "fit/output/brep_layout.h"
#include "fit/cells/fit_cell.h"
#include "fit/cells/grow_surfaces.h"
#include "fit/cells/projected_points.h"
#include "fit/output/sample_curve_points.h"
#include "fit/output/sample_trimmed_surface.h"
#include "fit/brep/write_brep_mesh.h"
#include "fit/output/write_step.h"
#include "io/atomic_output_folder.h"
#include "io/npy.h"
#include "io/output_file.h"
#include "io/ply.h"

namespace nvd::fit {

namespace fs = std::filesystem;

namespace {

constexpr double kSurfaceDensity = 10000;  // per unit area, canonical (the ground truth's)
constexpr double kCurveDensity = 1000;     // per unit length

// The surface of the grid node nearest to p; failing that, the closest surface among those
// owning a node within two voxels; -1 when none.
int segmentPoint(const Reconstruction& r, const std::vector<int32_t>& owner, int R, const Vec3d& p) {
  int idx[3];
  for (int a = 0; a < 3; ++a) {
    idx[a] = int(std::lround((p[a] + 1.0) * 0.5 * (R - 1)));
    if (idx[a] < 0 || idx[a] >= R) return -1;
  }
  const size_t v = (size_t(idx[0]) * R + idx[1]) * R + idx[2];
  if (owner[v] >= 0) return owner[v];
  int best = -1;
  double best_distance = 1e30;
  for (int dx = -2; dx <= 2; ++dx)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dz = -2; dz <= 2; ++dz) {
        const int x = idx[0] + dx, y = idx[1] + dy, z = idx[2] + dz;
        if (x < 0 || y < 0 || z < 0 || x >= R || y >= R || z >= R) continue;
        const int32_t s = owner[(size_t(x) * R + y) * R + z];
        if (s < 0) continue;
        const double d = surfaceDistance(r.surfaces[s].surface, p);
        if (d < best_distance) best_distance = d, best = s;
      }
  return best;
}
// The input points in user units, each with the index of the surface it lies on.
io::PlyPoints segmentation(const Reconstruction& r, const std::vector<int32_t>& owner, int R, const PointCloud& points,
                           const CanonicalFrame& f) {
  io::PlyPoints segmentation;
  auto& index = segmentation.int_props["primitive_index"];
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3d p = points.points[i].cast<double>();
    segmentation.points.push_back(f.toUser(p).cast<float>());
    index.push_back(segmentPoint(r, owner, R, p));
  }
  if (points.hasNormals()) segmentation.normals = points.normals;
  return segmentation;
}

}  // namespace

eval::EvaluationLayout reconstructionLayout(const Reconstruction& r, const UdfGrid& udf, const CanonicalFrame& f,
                                            uint64_t seed) {
  const double h = gridSpacing(udf.resolution);
  eval::EvaluationLayout layout;
  auto user = [&](const Vec3d& p) -> Vec3f { return f.toUser(p).cast<float>(); };
  for (const auto& v : r.vertices) layout.vertices.push_back(user(v.position));
  std::mt19937 rng(uint32_t(seed) + 17u);
  for (const auto& c : r.curves) {
    layout.curves.emplace_back();
    for (const auto& p : sampleCurve(c.curve, kCurveDensity, rng)) layout.curves.back().push_back(user(p));
  }
  std::vector<std::vector<const Curve*>> surface_curves(r.surfaces.size());
  for (const auto& c : r.curves)
    for (int s : c.surfaces) surface_curves[s].push_back(&c.curve);
  for (size_t s = 0; s < r.surfaces.size(); ++s) {
    const FitPoints support = projectedPoints(udf, r.surfaces[s].nodes, 0.25 * h);
    layout.surfaces.emplace_back();
    for (const auto& p : sampleTrimmedSurface(r.surfaces[s].surface, support.points, surface_curves[s], h,
                                              kSurfaceDensity, seed * 7919 + s))
      layout.surfaces.back().push_back(user(p));
  }
  for (size_t c = 0; c < r.curves.size(); ++c) {
    for (int s : r.curves[c].surfaces) layout.fe.push_back({s, int(c)});
    for (int v : r.curves[c].vertices) layout.ev.push_back({int(c), v});
  }
  std::sort(layout.fe.begin(), layout.fe.end());
  std::sort(layout.ev.begin(), layout.ev.end());
  return layout;
}

void writeReconstruction(const std::string& dir, const Reconstruction& r, const UdfGrid& udf, const PointCloud& points,
                         const ReconstructionInfo& info, const SolidResult* solid,
                         const std::function<void(const std::string& tmp_dir)>& write_extra) {
  const CanonicalFrame& f = info.frame;
  io::AtomicOutputFolder folder(dir);
  const fs::path& temp = folder.temporary();
  const bool from_brep = info.layout == LayoutSource::Brep && solid && solid->valid;
  if (info.layout == LayoutSource::Brep && !from_brep)
    throw Error(dir + ": --layout brep needs a valid solid, and none was built" +
                (solid ? " (" + solid->status + ")" : std::string(" (--no-solid)")));
  eval::writeEvaluationLayout(temp.string(), from_brep ? brepLayout(*solid, f, info.seed)
                                                       : reconstructionLayout(r, udf, f, info.seed));
  folder.checkpoint();

  const auto owner = ownerGrid(r, udf.nodeCount());
  io::writePlyPoints((temp / "segmentation.ply").string(), segmentation(r, owner, udf.resolution, points, f));
  folder.checkpoint();

  // Developers' view of which surface owns each node (64 MB at 256^3, so not by default).
  if (const char* debug = std::getenv("NVD_WRITE_OWNER_GRID"); debug && std::string(debug) == "1") {
    const size_t R = size_t(udf.resolution);
    io::writeNpy((temp / "owner.npy").string(), {R, R, R}, owner.data());
  }

  if (solid && !solid->shape.IsNull()) {
    writeStep((temp / "model.step").string(), solid->shape, f);
    folder.checkpoint();
    writeBRepMeshPly((temp / "model_mesh.ply").string(), solid->shape, f, solid->face_surfaces);
    folder.checkpoint();
  }

  io::OutputFile json((temp / "model.json").string());
  nlohmann::json model = reconstructionJson(r, info, solid);
  model["layout"] = from_brep ? "brep" : "cells";
  json.text(model.dump(1));
  json.text("\n");
  json.close();

  folder.checkpoint();
  if (write_extra) write_extra(temp.string());
  folder.checkpoint();

  folder.commit();
}

}  // namespace nvd::fit
