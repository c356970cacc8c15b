#pragma once
// Text point clouds, one point per line: "x y z" or "x y z nx ny nz" (separators: spaces,
// tabs, commas, semicolons). PTS files may start with a point-count line and may carry
// "x y z intensity [r g b]" (4 or 7 columns; the extras are ignored). '#' lines are comments,
// and a first line of column names without any number is skipped as a header.
#include <string>

#include "core/geometry.h"

namespace nvd::io {

PointCloud readXyz(const std::string& path);  // .xyz and .pts alike
void writeXyz(const std::string& path, const PointCloud& cloud);
void writePts(const std::string& path, const PointCloud& cloud);  // leading count line

}  // namespace nvd::io
