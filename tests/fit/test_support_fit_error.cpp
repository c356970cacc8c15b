// fit::supportWeightedFitError: each surface's error weighted by its support nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "fit/support_fit_error.h"

using namespace nvd::fit;

namespace {

ReconstructedSurface surfaceWith(double error, size_t nodes) {
  ReconstructedSurface s;
  s.error = error;
  s.nodes.resize(nodes);
  return s;
}

TEST(SupportWeightedFitError, WeighsEachSurfaceByItsSupport) {
  Reconstruction model;
  model.surfaces = {surfaceWith(1.0, 300), surfaceWith(3.0, 100)};
  EXPECT_DOUBLE_EQ(supportWeightedFitError(model), (1.0 * 300 + 3.0 * 100) / 400);
  // Splitting a surface into two of the same error changes nothing; a small badly fitting
  // facet moves the mean by its share only.
  model.surfaces = {surfaceWith(1.0, 150), surfaceWith(1.0, 150), surfaceWith(3.0, 100)};
  EXPECT_DOUBLE_EQ(supportWeightedFitError(model), 1.5);
}

TEST(SupportWeightedFitError, NoSupportedSurfaceIsInfinitelyBad) {
  Reconstruction model;
  EXPECT_TRUE(std::isinf(supportWeightedFitError(model)));
  model.surfaces = {surfaceWith(0.5, 0)};
  EXPECT_TRUE(std::isinf(supportWeightedFitError(model)));
}

}  // namespace
