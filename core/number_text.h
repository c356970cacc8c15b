#pragma once
// Numbers for messages and tables. numberText: six significant digits, no trailing zeros ("%.6g").
#include <cmath>
#include <cstdio>
#include <string>

namespace nvd {

inline std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A share in [0, 1] as whole percent, rounded down so that "100 %" means all: "93 %".
inline std::string percentText(double share) { return std::to_string(int(std::floor(100.0 * share))) + " %"; }

}  // namespace nvd
