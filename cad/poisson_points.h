#pragma once
// A simulated scan: `count` Poisson-disk points on the part's surfaces with outward
// normals, like the authors' input clouds (vcg PoissonPruningExact, reference notes §0).
// Method: 10*count uniform samples (sampleFace, area-proportional over faces), then greedy
// dart-throwing pruning in a fixed random order with a hash grid; the pruning radius is
// bisected to the largest one that still keeps >= count points, and the surplus (a few
// points) is dropped at random. Every pair of returned points is >= min_spacing apart.
#include <cstdint>

#include "cad/ground_truth.h"
#include "cad/primitive_samples.h"

namespace nvd::cad {

struct PoissonPoints {
  PrimitiveSamples samples;   // primitive = surface index
  double min_spacing = 0.0;   // the pruning radius that was used
};

// The shape must be triangulated (triangulateShape) for fast sampling.
PoissonPoints poissonDiskPoints(const GroundTruth& gt, size_t count, uint64_t seed = 0);

// The pruning step alone: greedy, in the given order, keep a point iff no kept point is
// closer than `radius`. Returns the indices kept.
std::vector<size_t> pruneToPoissonDisk(const std::vector<Vec3d>& points, const std::vector<size_t>& order,
                                       double radius);

}  // namespace nvd::cad
