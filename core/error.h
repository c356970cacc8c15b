#pragma once
// One error type for the whole program: its message is a single line that names the
// input and the problem, so the CLI can print it as-is and exit non-zero.
#include <stdexcept>
#include <string>

namespace nvd {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace nvd
