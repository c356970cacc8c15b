#include "grid/udf_input.h"

#include <chrono>

#include "core/error.h"
#include "io/canonical.h"
#include "io/grid_npy.h"
#include "io/input_file.h"
#include "io/readers.h"

namespace nvd::grid {

UdfInput loadOrComputeUdf(gpu::Context& context, const std::string& path, int resolution, const UdfOptions& options,
                          const CanonicalFrame* given_frame) {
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
    in.udf = computePointUdf(context, in.points, resolution, options);
    in.kind = "point cloud";
    in.elements = in.points.size();
  }
  in.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return in;
}

}  // namespace nvd::grid
