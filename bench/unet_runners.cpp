#include "bench/unet_runners.h"

namespace nvd::bench {

std::vector<UNetRunner>& unetRunnerRegistry() {
  static std::vector<UNetRunner> registry;
  return registry;
}

}  // namespace nvd::bench
