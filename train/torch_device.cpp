#include "train/torch_device.h"

#include <ATen/Context.h>

#include "core/error.h"

namespace nvd::train {

torch::Device trainingDevice(const std::string& name) {
  const bool cuda = torch::cuda::is_available();
  if (name == "cpu" || (name == "auto" && !cuda)) return torch::kCPU;
  if (name == "cuda" || name == "auto") {
    if (!cuda)
      throw Error("--device cuda: this libtorch sees no CUDA device (a CPU-only build, or no GPU visible); use "
                  "--device cpu");
    // Every convolution of a fit has one of a few fixed shapes (32^3 patches), so letting cuDNN
    // time its algorithms once per shape pays for itself after the first steps.
    at::globalContext().setBenchmarkCuDNN(true);
    return torch::Device(torch::kCUDA, 0);
  }
  throw Error("--device must be auto, cpu or cuda, got " + name);
}

std::string describeDevice(const torch::Device& device) {
  if (!device.is_cuda()) return "cpu";
  return "cuda (" + std::to_string(torch::cuda::device_count()) + " visible)";
}

std::string torchErrorText(const c10::Error& e) {
  const std::string message = e.what_without_backtrace();
  return message.substr(0, message.find('\n'));
}

std::string torchAwareErrorText(const std::exception& e) {
  if (const auto* torch_error = dynamic_cast<const c10::Error*>(&e)) return "libtorch: " + torchErrorText(*torch_error);
  return e.what();
}

}  // namespace nvd::train
