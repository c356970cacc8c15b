#pragma once
// The ground truth of primitives from the ground truth of a file's faces: CAD systems split
// one surface into several faces (two half cylinders at a seam, a plane cut by the
// modelling history) and one circle into several arcs; scored per face, a method that
// returns the one cylinder matches half of it.
//
// - Surfaces: faces on one geometric surface (onSameSurface: same type and parameters) are
//   one surface, connected or not. The raw-scans notes (§3) suggest OCC's UnifySameDomain,
//   which merges only faces sharing an edge; disjoint faces are merged here too because a
//   reconstruction's layout is built that way (one primitive per fitted surface, whatever
//   faces it bounds: fit/output/brep_layout), and the authors' GT merges curves by geometry alone,
//   connected or not (reference notes §3). Free-form faces are never merged.
// - Curves: an edge between two faces of one merged surface is dropped (counted in
//   inner_edges), like a seam. Edges on one curve (onSameCurve) between the same merged
//   surfaces are one curve: its edges are the union, its length their sum, closed when
//   every vertex of its edges joins two of them (the arcs of a full circle).
// - Corners: vertices where >= 2 distinct merged curves meet; FE and EV are recomputed.
// Ids keep the per-face order: a merged primitive takes the place of its first member, so a
// shape with nothing to merge comes back unchanged.
#include "cad/ground_truth.h"

namespace nvd::cad {

GroundTruth mergeSameSurfaces(const GroundTruth& per_face);

}  // namespace nvd::cad
