#pragma once
// The B-Rep stage of a reconstruction: the occupancy of the UDF grid (fit/brep/solid_occupancy.h),
// oriented surface points from the grid plus the input points, and the arrangement of the
// fitted surfaces labelled inside/outside (fit/brep/build_solid.h), which also measures how many of
// the input points its faces explain (fit/brep/points_on_faces.h).
#include "core/geometry.h"
#include "core/grid.h"
#include "fit/brep/build_solid.h"
#include "fit/model/reconstruction.h"

namespace nvd::fit {

SolidResult buildModelSolid(const Reconstruction& r, const UdfGrid& udf, const PointCloud& canonical_points);

// The model with the solid's surfaces: snapped into tangency (fit/brep/build_solid.h, step 1), the
// ones model.step's faces lie on, so model.json, the evaluation layout and model.step agree.
// Each surface keeps its fit error (measured on its support before the snap, which moves it
// by at most snap_voxels). A solid that never reached its surfaces (no occupancy, too many
// surfaces) leaves the model as it is.
Reconstruction withSolidSurfaces(Reconstruction model, const SolidResult& solid);

}  // namespace nvd::fit
