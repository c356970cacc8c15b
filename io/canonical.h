#pragma once
// Read + validate + move into the canonical frame (core/frame.h) in one call: what every
// command does with its input. The frame is returned so results can go back to user units.
#include <string>

#include "core/frame.h"
#include "core/geometry.h"

namespace nvd::io {

// Normals, when present, are rescaled to unit length; if every normal is zero (a writer's
// placeholder) they are dropped, while a mix of zero and non-zero normals is an error.
// `given_frame` replaces the input's own bounding-box frame (e.g. the ground truth's frame,
// so that a reconstruction's grid lines up with `nvd gt --labels`).
PointCloud loadPointCloudCanonical(const std::string& path, CanonicalFrame* frame_out,
                                   const CanonicalFrame* given_frame = nullptr);
TriangleMesh loadMeshCanonical(const std::string& path, CanonicalFrame* frame_out,
                               const CanonicalFrame* given_frame = nullptr);

// The same for data already in memory (`source` names it in errors).
CanonicalFrame canonicalize(PointCloud& cloud, const std::string& source, const CanonicalFrame* given_frame = nullptr);
CanonicalFrame canonicalize(TriangleMesh& mesh, const std::string& source, const CanonicalFrame* given_frame = nullptr);

// The frame a JSON file names: {"center": [x,y,z], "scale": s} at its top level, or under
// "grid_frame" (what `nvd gt` writes into gt.json). Throws nvd::Error naming the file.
CanonicalFrame readFrameJson(const std::string& path);

}  // namespace nvd::io
