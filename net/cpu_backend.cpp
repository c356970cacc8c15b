#include <tbb/global_control.h>

#include <cstring>
#include <fstream>

#include "net/backend.h"
#include "net/cpu_ops.h"

namespace nvd::net {

namespace {
std::string cpuModelName() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown CPU";
}
}  // namespace

CpuReferenceBackend::CpuReferenceBackend(FoldedUNet net) : net_(std::move(net)) {}

std::string CpuReferenceBackend::device() const {
  return cpuModelName() + ", " + std::to_string(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)) + " TBB threads";
}

void CpuReferenceBackend::forward(const float* patches, int count, float* logits) {
  const UNetArchitecture& arch = net_.architecture;
  const size_t in_floats = size_t(arch.input_channels) * kPatchVoxels;
  const size_t out_floats = size_t(arch.output_channels) * kPatchVoxels;
  for (int n = 0; n < count; ++n) {
    Volume input(arch.input_channels, kPatchSize, kPatchSize, kPatchSize);
    std::memcpy(input.data.data(), patches + n * in_floats, in_floats * sizeof(float));
    const Volume out = unetForward(net_, input);
    std::memcpy(logits + n * out_floats, out.data.data(), out_floats * sizeof(float));
  }
}

}  // namespace nvd::net
