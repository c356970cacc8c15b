#pragma once
// The libtorch device nvd-train fits and evaluates on. The same trainer builds against Debian's
// CPU-only libtorch-dev and against a CUDA libtorch (PyTorch's torch.utils.cmake_prefix_path),
// so the choice is made at run time: "auto" is the first CUDA device when this libtorch sees
// one, else the CPU; "cpu" and "cuda" name one and "cuda" fails in one line where there is none.
#include <string>

#include <torch/torch.h>

namespace nvd::train {

torch::Device trainingDevice(const std::string& name);

// "cpu", or "cuda (N visible)" for the log.
std::string describeDevice(const torch::Device& device);

}  // namespace nvd::train
