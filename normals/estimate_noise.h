#pragma once
// Noise of a point cloud (standard deviation, canonical units). For a sample of points: the
// k nearest neighbours in their PCA frame, a quadric height field h = a x^2 + b xy + c y^2 +
// d x + e y + f fitted to them (so curvature is not taken for noise), and the point's own
// height residual. The median of the absolute residuals, scaled by 1.4826 (the normal
// distribution's MAD factor), is robust to the points near edges, where one quadric cannot
// follow both faces; clean CAD samples give nearly 0 and Gaussian noise its sigma.
#include "core/geometry.h"

namespace nvd::normals {

double estimateNoise(const PointCloud& canonical, int neighbours = 20);

}  // namespace nvd::normals
