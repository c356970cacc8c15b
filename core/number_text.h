#pragma once
// A number for a message or a table: six significant digits, no trailing zeros ("%.6g").
#include <cstdio>
#include <string>

namespace nvd {

inline std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace nvd
