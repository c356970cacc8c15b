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

// A libtorch error's message without its backtrace, first line only, for a one-line error.
std::string torchErrorText(const c10::Error& e);
// Any error's one-line text: a libtorch error as "libtorch: " + torchErrorText, others what().
std::string torchAwareErrorText(const std::exception& e);

}  // namespace nvd::train
