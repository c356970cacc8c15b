#pragma once
// Read + validate + move into the canonical frame (core/frame.h) in one call: what every
// command does with its input. The frame is returned so results can go back to user units.
#include <string>

#include "core/frame.h"
#include "core/geometry.h"

namespace nvd::io {

// Normals, when present, are rescaled to unit length; if every normal is zero (a writer's
// placeholder) they are dropped, while a mix of zero and non-zero normals is an error.
PointCloud loadPointCloudCanonical(const std::string& path, CanonicalFrame* frame_out);
TriangleMesh loadMeshCanonical(const std::string& path, CanonicalFrame* frame_out);

// The same for data already in memory (`source` names it in errors).
CanonicalFrame canonicalize(PointCloud& cloud, const std::string& source);
CanonicalFrame canonicalize(TriangleMesh& mesh, const std::string& source);

}  // namespace nvd::io
