#include "grid/udf_input.h"

#include <chrono>

#include "core/error.h"
#include "io/canonical.h"
#include "io/grid_npy.h"
#include "io/input_file.h"
#include "io/readers.h"
#include "normals/prepare_cloud.h"

namespace nvd::grid {

UdfInput loadOrComputeUdf(gpu::Context& context, const std::string& path, int resolution, const UdfOptions& options,
                          const CanonicalFrame* given_frame, bool with_pca_udf) {
  UdfInput in;
  const auto t0 = std::chrono::steady_clock::now();
  if (io::fileExtension(path) == ".npy") {
    in.udf = io::readUdfNpy(path);
    if (in.udf.channels != 4) throw Error(path + ": a UDF grid needs 4 channels (d, gx, gy, gz), this one has only d");
    in.kind = "udf grid";
  } else if (io::detectInputKind(path) == io::InputKind::Mesh) {
    const TriangleMesh mesh = io::loadMeshCanonical(path, &in.frame, given_frame);
    in.udf = computeMeshUdf(context, mesh, resolution, options);
    in.points.points = mesh.vertices;
    in.kind = "mesh";
    in.elements = mesh.triangles.size();
  } else {
    in.points = io::loadPointCloudCanonical(path, &in.frame, given_frame);
    in.elements = in.points.size();
    in.kind = "point cloud";
    if (options.max_points > 0 && in.points.size() > options.max_points) {
      PointCloud thinned;
      const size_t n = in.points.size(), m = options.max_points;
      for (size_t i = 0; i < m; ++i) {
        const size_t k = size_t((unsigned __int128)i * n / m);
        thinned.points.push_back(in.points.points[k]);
        if (in.points.hasNormals()) thinned.normals.push_back(in.points.normals[k]);
      }
      in.points = std::move(thinned);
      in.kind = "point cloud thinned to " + std::to_string(m) + " points";
    }
    computeCloudUdf(context, in, resolution, options, with_pca_udf);
  }
  in.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return in;
}

void computeCloudUdf(gpu::Context& context, UdfInput& in, int resolution, const UdfOptions& options,
                     bool with_pca_udf) {
  normals::PrepareOptions prepare;
  prepare.estimate_missing = options.estimate_missing_normals && options.use_input_normals && options.surface_aware;
  prepare.denoise = options.denoise;
  prepare.voxel = gridSpacing(resolution);
  normals::PreparedCloud prepared = normals::prepareCloud(std::move(in.points), prepare);
  in.points = std::move(prepared.cloud);
  in.normals = prepared.normals;
  in.normal_estimate = prepared.normal_estimate;
  in.denoise = prepared.denoise;
  in.input_normals = options.use_input_normals && in.points.hasNormals();
  if (with_pca_udf && in.input_normals && options.surface_aware) {
    PointUdfPair pair = computePointUdfPair(context, in.points, resolution, options);
    in.udf = std::move(pair.with_normals);
    in.pca_udf = std::move(pair.pca_normals);
  } else {
    in.udf = computePointUdf(context, in.points, resolution, options);
  }
}

}  // namespace nvd::grid
