#pragma once
// A closed B-Rep solid from fitted surfaces by arrangement and selection (PolyFit / Kinetic
// Shape Reconstruction, extended to quadrics):
//   0. near-identical surfaces are kept once;
//   1. near-tangent neighbours are snapped into exact contact (a fillet that misses its
//      plane by a gap would otherwise vanish from the arrangement);
//   2. every surface becomes one face bounded by a padded box around the part (its full
//      extent, periodic faces whole, clipped to the box), and BOPAlgo_MakerVolume splits the
//      box into closed cells;
//   3. each cell is labelled inside or outside by a minimum cut (Dinic max-flow) of
//        E = sum_cells data(c) + sum_faces between differently labelled cells  w * area,
//      data(c) = votes from the occupancy grid nodes in c (each node is mapped to its cell by
//      the side of every surface it lies on, the cell's "sign vector") plus, for input points
//      with normals, an inside vote just behind and an outside vote just in front of the
//      point's foot on its surface (this is what labels walls thinner than the band); the
//      area term decides cells without votes (fillet corners, slivers, small holes), less
//      the share of a face that input points cover (with or without normals; PolyFit's
//      coverage), and the box faces count as boundary of an inside cell;
//   4. edges where more than two labelled boundaries meet (two inside cells touching along an
//      edge only) are repaired by flipping the cheapest cell around them;
//   5. the inside cells are merged (BOPAlgo_CellsBuilder, RemoveInternalBoundaries), faces of
//      one surface unified (ShapeUpgrade_UnifySameDomain, kept only when the result still
//      checks), and the result is checked: one solid, BRepCheck_Analyzer valid, no free or
//      non-manifold edges, positive volume (an empty compound is "valid" to BRepCheck).
// Everything is in the canonical frame. Never reports a solid that is not one.
#include <TopoDS_Shape.hxx>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "core/grid.h"
#include "fit/brep/solid_check.h"
#include "fit/primitives/surface.h"

namespace nvd::fit {

struct SolidOptions {
  double pad_voxels = 3.0;        // box padding around the non-outside nodes (and points)
  double snap_voxels = 1.0;       // snap near-tangent pairs within this gap; <= 0: no snapping
  double snap_angle = 0.02;       // radians: axis parallel / perpendicular within this to snap
  double area_weight = 0.05;      // area penalty: a face of one voxel face area costs this many voxel votes
  double point_weight = 1.0;      // one oriented input point's vote, in voxel votes
  double point_offset_voxels = 0.2;  // inside/outside probes this far from the point's foot
  double min_normal_agreement = 0.85; // |cos| between a point's normal and its surface's, to vote
  double point_reach_voxels = 2.0;   // a point farther than this from every surface is ignored
  double edge_margin_voxels = 0.25;  // a point as near (within this) to a second surface is ignored
  double coverage_gain = 1.0;     // covered share of a face = gain * coverage cells * cell area / face area (<= 1)
  size_t max_vote_nodes = 400000; // occupancy nodes used (strided beyond)
  long max_classifications = 40000; // vote points that need point-in-cell tests; past it, points are left out (reported)
  bool unify = true;              // ShapeUpgrade_UnifySameDomain after the merge (checked), time-limited below
  // Bounds on OCC's cost, which grows far faster than the face count: UnifySameDomain ran for
  // over 15 minutes on a 2-core machine for a merged shape from an analytic-boundary part, and
  // for over 5 minutes on occt-misc's screw (10 surfaces) with the ground-truth boundary; it
  // polls no progress indicator, so it runs in a child process killed after max_unify_seconds.
  int max_unify_faces = 300;      // larger merged shapes keep their split faces
  double max_unify_seconds = 10.0;
  double max_unify_group_seconds = 1.0;  // one surface's faces (fit/brep/unify_faces_per_surface.h); past it, left out
  int max_surfaces = 120;         // more surfaces: no arrangement is tried (reported)
  double max_seconds = 30.0;      // budget for OCC's booleans (arrangement, cell merge): past it they stop (reported)
  int max_cells = 2500;           // larger arrangements are not labelled (reported)
  // OCC's parallel mode in the booleans (its TBB threads, capped by NVD_THREADS like ours): the
  // arrangement 4.2 -> 3.1 s on the flange, outputs byte-identical on 7 parts and with one thread.
  bool parallel = true;
  bool parallel_votes = true;     // the votes' point-in-cell tests on all cores (same result)
  double fuzzy = 0.0;             // boolean fuzzy value; 0: OCC's default (Precision::Confusion)
  int max_repairs = 32;           // non-manifold edge repairs (cell flips)
  // Separate solids besides the largest are kept when they have this share of its volume and
  // this share of their boundary covered by input points (a part of several bodies).
  double min_component_share = 0.02;
  double min_component_coverage = 0.3;
  bool local_faces = true;        // bound faces to their supports (see buildSolid)
  double local_margin_voxels = 8.0;
  double max_retry_seconds = 10.0;  // a failed local-face attempt that took less is retried with whole faces
  // > 0: the share of buildSolid's input_points within this of the solid's faces is measured
  // (points_on_faces); a valid solid below min_points_on_faces is retried with whole faces
  // and, if still below, reported as probably wrong.
  double points_within = 0;
  double min_points_on_faces = 0.9;
};

struct SolidResult {
  TopoDS_Shape shape;             // canonical frame: the solid, else the best shell / faces
  bool valid = false;             // solids (one per body), BRepCheck valid, closed, manifold, volume > 0
  bool closed = false;            // no free edges
  bool is_solid = false;          // shape is a TopoDS_Solid (an invalid merge is handed out as its shells)
  bool unified = false;           // UnifySameDomain's result over the whole solid was kept
  int merged_surfaces = 0;        // surfaces whose split faces were merged on their own (kept)
  bool reaches_box = false;       // a face lies on the padded box: a surface is missing, the volume is wrong
  double volume = 0;              // canonical units^3 (0 unless a solid came out)
  double points_on_faces = -1;    // share of the input points on its faces (fit/brep/points_on_faces.h); -1: not measured
  std::vector<char> on_faces;     // per input point, 1 when within points_within of the faces (empty: not measured)
  int faces = 0, edges = 0, vertices = 0;
  int solids = 0;                 // solids in shape (small separate ones dropped)
  int cells = 0, inside_cells = 0, unlabelled_cells = 0;  // unlabelled: no vote reached it
  int snapped = 0;                // surfaces moved into tangency
  int duplicates = 0;             // near-identical surfaces dropped
  int repairs = 0;                // cells flipped to repair non-manifold edges
  int input_faces = 0;            // surfaces that gave a face inside the box
  std::string construction = "arrangement";
  bool whole_faces = false;       // the faces were the whole surfaces in the box, not bounded to their supports
  double seconds = 0;
  std::vector<std::pair<std::string, double>> stage_seconds;  // faces, arrangement, cells, votes, cut, merge, unify
  std::string status;             // "ok", or one line saying what failed
  std::vector<int> face_surfaces; // per face of shape (TopExp::MapShapes order): surface index, -1: box
  std::vector<Surface> snapped_surfaces;  // the surfaces after snapping (what the faces lie on)
};

// occupancy: -1 outside / +1 inside / 0 unknown (fit/brep/solid_occupancy.h), any resolution >= 2.
// points: the input cloud in the canonical frame; may be empty. Its normals, when present,
// must point out of the material (oriented); they add the point votes.
// supports: per surface, points on it where it was found (may be empty, or empty for some):
// with options.local_faces, planes, cylinders and cones enter the arrangement only over
// their support's parameter range widened by local_margin_voxels, which keeps the
// arrangement of many surfaces small (each face meets its neighbours, not the whole part).
// input_points: the cloud as given (canonical frame), for options.points_within.
SolidResult buildSolid(const std::vector<Surface>& surfaces, const Grid3<int8_t>& occupancy,
                       const PointCloud& points, const SolidOptions& options = {},
                       const std::vector<std::vector<Vec3d>>& supports = {},
                       const std::vector<Vec3f>& input_points = {});

// "valid closed solid, 12 faces" (or "3 valid closed solids, ...", and "..., a surface is
// missing" when it reaches the padded box); for a valid result.
std::string solidSummary(const SolidResult& r);


}  // namespace nvd::fit
