#pragma once
// The B-Rep stage of a reconstruction: the occupancy of the UDF grid (fit/solid_occupancy.h),
// oriented surface points from the grid plus the input points, and the arrangement of the
// fitted surfaces labelled inside/outside (fit/build_solid.h), which also measures how many of
// the input points its faces explain (fit/points_on_faces.h).
#include "core/geometry.h"
#include "core/grid.h"
#include "fit/build_solid.h"
#include "fit/reconstruction.h"

namespace nvd::fit {

SolidResult buildModelSolid(const Reconstruction& r, const UdfGrid& udf, const PointCloud& canonical_points);

}  // namespace nvd::fit
