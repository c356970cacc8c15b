// The NVD-Net boundary source. Built against net/ and the Vulkan U-Net backend when both
// exist in this build (NVD_GRID_HAVE_NETWORK); otherwise it reports that it is missing.
#include "core/error.h"
#include "grid/boundary.h"

#ifdef NVD_GRID_HAVE_NETWORK
#include "engine/unet_vulkan.h"
#include "net/folded.h"
#include "net/inference.h"
#include "net/weights.h"
#endif

namespace nvd::grid {

bool networkBoundaryAvailable() {
#ifdef NVD_GRID_HAVE_NETWORK
  return true;
#else
  return false;
#endif
}

BoundaryMask networkBoundary(gpu::Context& context, const UdfGrid& udf, const BoundaryOptions& boundary) {
#ifdef NVD_GRID_HAVE_NETWORK
  if (boundary.path.empty()) throw Error("boundary nvd: --weights FILE is required");
  const net::FoldedUNet folded = net::foldBatchNorm(net::readUNetWeights(boundary.path));
  gpu::VulkanUNetBackend backend(folded, context);
  net::InferenceOptions options;
  options.band = boundary.band;
  options.flip_tta = boundary.flip_tta;
  return net::predictBoundary(udf, backend, options).mask;
#else
  (void)context;
  (void)udf;
  (void)boundary;
  throw Error("boundary nvd: this build has no network backend (the net module and the Vulkan U-Net are not built)");
#endif
}

}  // namespace nvd::grid
