#pragma once
// NumPy .npy arrays (format 1.0/2.0/3.0, C order). Supported dtypes: <f4, <i4, |u1 (and
// their big-endian twins on read). Every failure throws nvd::Error naming the file.
#include <cstdint>
#include <string>
#include <vector>

namespace nvd::io {

struct NpyArray {
  std::string dtype;             // numpy descr normalised to little endian: "<f4", "<i4", "|u1"
  std::vector<size_t> shape;
  std::vector<uint8_t> bytes;    // little-endian element data, C order
  std::string path;              // where it was read from (named in error messages)
  size_t elementCount() const;
  std::vector<float> asFloat() const;     // throws unless dtype is <f4
  std::vector<int32_t> asInt32() const;   // throws unless dtype is <i4
  std::vector<uint8_t> asUint8() const;   // throws unless dtype is |u1
};

// Throws on: missing/empty file, bad magic, unsupported version, malformed header dict,
// fortran_order True, unsupported dtype, truncated or over-long data.
NpyArray readNpy(const std::string& path);
// Version 1.0 header, little endian, C order; shape may be empty (a scalar).
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const float* data);
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const int32_t* data);
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const uint8_t* data);

}  // namespace nvd::io
