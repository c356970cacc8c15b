#pragma once
// The distances every stage of the fit compares against, in canonical units, derived from
// the grid spacing and the input's noise so that one set of rules serves R = 64 .. 512 and
// clean or noisy scans alike.
#include <algorithm>

namespace nvd::fit {

// The largest size a fitted primitive may have (a radius, a semi-axis, a torus's or a cone
// apex's distance from the origin), in canonical units, where the part's bounding-box
// diagonal is 1.6: past it a curved type has absorbed a flat patch or a straight run, and the
// fitter rejects it so the simpler type wins. The one bound of every fitter.
inline constexpr double kMaxPrimitiveSize = 100.0;

struct FitTolerances {
  double voxel = 2.0 / 255;   // grid spacing h
  double noise = 0.0;         // estimated noise of the input (std. dev.), 0 for clean data
  // The points were moved onto their local surfaces (normals/denoise_points.h); `noise` stays
  // the input's.
  bool denoised = false;
  // A primitive explains a cell when its mean distance to the cell's points is below this.
  double surface() const { return std::max(0.2 * voxel, 2.0 * noise); }
  // ... and one primitive alone explains a whole cell (else RANSAC splits it) below this. The
  // denoised points of one face sit 0.15-0.25 sigma from its fit (the faces of occt-misc parts
  // at 0.5 and 1 % noise), while a torus through a cell that holds two faces (a plane and a
  // sphere; a slot's flat sides and round ends) misses them by 0.55-0.75 sigma, which the 2
  // sigma of surface() lets pass for one surface.
  double cellSurface() const { return denoised ? std::max(0.2 * voxel, 0.4 * noise) : surface(); }
  double curve() const { return std::max(1.0 * voxel, 2.0 * noise); }
  // A simpler surface type wins when its error exceeds the best one's by at most 1.5x + this
  // (the factor covers noise; this only ties exact fits).
  double slack() const { return 0.002 * voxel; }
  // The same on projected nodes, whose UDF error (~0.15 voxel) a more flexible type absorbs
  // in part.
  double projectedSlack() const { return 0.1 * voxel; }
  // A point is an inlier of a primitive (RANSAC, growth into the boundary layer) below this.
  double inlier() const { return std::max(0.5 * voxel, 3.0 * noise); }
  // RANSAC's inlier distance (a cell one primitive does not explain, the residue, the
  // completion's clusters). A denoised face's points sit within about a sigma of it, and 3
  // sigma lets a plane take 40 degrees of a cylinder it is tangent to, or a cone through both
  // faces win by its members. The completion's clusters too (ReconstructOptions::denoised).
  double ransacInlier() const { return denoised ? std::max(0.5 * voxel, 1.5 * noise) : inlier(); }
  // Whether the noise, not the grid, sets the inlier distance: then a handful of points cannot
  // show a surface of their own, where a handful of exact samples can.
  bool noiseSetsInlier() const { return 3.0 * noise > 0.5 * voxel; }
  // An input point farther than this from every fitted surface (or solid face) near it is
  // unexplained: the residue's points, points_on_faces' bar, the completion's clusters. Twice
  // the inlier distance: fits miss clean samples by a fraction of a voxel, and noise by its spread.
  double unexplained() const { return 2.0 * inlier(); }
  // A cell whose points all sit this close to their centroid is a vertex.
  double vertexSpread() const { return 1.5 * voxel; }
  // Curve trimming and vertex snapping work at this scale.
  double joint() const { return std::max(2.5 * voxel, 4.0 * noise); }
};

}  // namespace nvd::fit
