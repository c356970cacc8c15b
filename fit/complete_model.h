#pragma once
// Completion: what the solid leaves unexplained becomes new surfaces (issue 29). The input
// points farther than twice the inlier distance from the solid's faces are clustered
// (fit/cells/point_clusters.h, links of a few point spacings); a cluster of at least a few tens of
// points is a feature the cells missed (a pocket wall, a hole a few voxels deep, a dimple, a
// fillet strip). Each cluster goes through sequential RANSAC at the points' own spacing
// (fit/cells/ransac_surfaces.h); a surface found with an axis or normal keeps it only when it is
// within a few degrees of one of the model's, onto which it is snapped (mechanical parts are
// aligned; a tilted cylinder along a fillet is not a feature). The surfaces take the band nodes
// beside their inliers, the curves
// and vertices are read off the new owners again, and the solid is rebuilt from all the
// surfaces. The new model is kept when its solid is at least as valid and explains more of
// the points; rounds repeat while they help. What is left is named in the status: a solid
// with an unexplained cluster is never reported "ok".
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/geometry.h"
#include "core/grid.h"
#include "fit/brep/build_solid.h"
#include "fit/cells/point_clusters.h"
#include "fit/reconstruct.h"
#include "fit/model/reconstruction.h"

namespace nvd::fit {

struct CompletionOptions {
  bool complete = true;           // false: only find and report the unexplained clusters
  double link_spacings = 2.5;     // cluster links, in the cloud's median point spacing ...
  double min_link_voxels = 2.0;   // ... and at least this many voxels
  size_t min_cluster_points = 20; // smaller groups are noise or slivers along an edge
  size_t min_inliers = 12;        // a new surface's RANSAC inliers, at least
  double min_normal_cos = 0.87;   // a model surface explains a point whose normal is within 30 degrees of its own
  double max_misalignment_degrees = 10.0;  // a found axis or normal this close to one of the model's is snapped onto it; farther: dropped
  int max_new_surfaces = 24;      // per round, over all clusters
  int max_rounds = 2;
  double max_seconds = 60.0;      // no new round starts past this
};

// What model.json and the progress line say of the completion.
struct CompletionReport {
  bool ran = false;
  std::vector<PointCluster> unexplained;  // clusters of input points off the kept solid's faces
  int added_surfaces = 0;
  int rounds = 0;                       // rounds whose result was kept
  int tried_rounds = 0;
  double seconds = 0;
};

struct Completion {
  Reconstruction model;                 // the input model plus the surfaces kept
  SolidResult solid;                    // its solid, with `status` naming what is still unexplained
  CompletionReport report;
};

// model and solid: fit::reconstruct's model (before withSolidSurfaces) and its buildModelSolid.
// points: the canonical cloud the model was fitted on; fit: the options it was fitted with;
// frame: the user's, for the positions the status names.
Completion completeModel(Reconstruction model, SolidResult solid, const UdfGrid& udf, const PointCloud& points,
                         const ReconstructOptions& fit, const CanonicalFrame& frame,
                         const CompletionOptions& options = {});

// "2 clusters of input points lie off the faces (310 points; the largest, 212, at (x, y, z))",
// in user coordinates; empty when there is none.
std::string unexplainedSummary(const std::vector<PointCluster>& clusters, const CanonicalFrame& frame);

}  // namespace nvd::fit
