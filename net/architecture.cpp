#include "net/architecture.h"

#include "core/error.h"

namespace nvd::net {

std::string UNetArchitecture::describe() const {
  return "in=" + std::to_string(input_channels) + " base=" + std::to_string(base_width) +
         " depth=" + std::to_string(depth) + " out=" + std::to_string(output_channels);
}

void UNetArchitecture::validate(const std::string& context) const {
  // Bounds are generous sanity limits; the paper's network is in=4 base=16 depth=4 out=1.
  // depth <= 5 keeps the coarsest level of a 32^3 patch at least 1 voxel wide.
  const bool ok = input_channels >= 1 && input_channels <= 64 && base_width >= 1 && base_width <= 256 &&
                  depth >= 1 && depth <= 5 && output_channels >= 1 && output_channels <= 64;
  if (!ok) throw Error(context + ": unsupported network architecture (" + describe() + ")");
}

}  // namespace nvd::net
