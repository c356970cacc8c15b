// NumPy .npy: "\x93NUMPY", major, minor, header length (u16 for 1.x, u32 for 2.x/3.x), a
// Python dict literal {'descr': ..., 'fortran_order': ..., 'shape': (...)} padded with
// spaces to a multiple of 64 bytes and ending in '\n', then the raw C-order elements.
#include "io/npy.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "io/ply_format.h"

namespace nvd::io {

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicBytes = 6;

std::string shapeText(const std::vector<size_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(shape[i]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

// Value text that follows 'key': in the header dict, up to the next top-level ',' or '}'.
bool dictValue(const std::string& dict, const std::string& key, std::string& value) {
  size_t at = std::string::npos;
  for (const char quote : {'\'', '"'}) {
    at = dict.find(std::string(1, quote) + key + quote);
    if (at != std::string::npos) break;
  }
  if (at == std::string::npos) return false;
  size_t colon = dict.find(':', at + key.size() + 2);
  if (colon == std::string::npos) return false;
  size_t i = colon + 1;
  while (i < dict.size() && dict[i] == ' ') ++i;
  size_t end = i;
  if (i < dict.size() && dict[i] == '(') {
    end = dict.find(')', i);
    if (end == std::string::npos) return false;
    ++end;
  } else if (i < dict.size() && (dict[i] == '\'' || dict[i] == '"')) {
    end = dict.find(dict[i], i + 1);
    if (end == std::string::npos) return false;
    ++i;  // strip quotes
  } else {
    while (end < dict.size() && dict[end] != ',' && dict[end] != '}') ++end;
  }
  value = dict.substr(i, end - i);
  while (!value.empty() && value.back() == ' ') value.pop_back();
  return true;
}

bool parseShape(const std::string& text, std::vector<size_t>& shape) {
  if (text.size() < 2 || text.front() != '(' || text.back() != ')') return false;
  shape.clear();
  size_t i = 1;
  const size_t stop = text.size() - 1;
  while (i < stop) {
    while (i < stop && (text[i] == ' ' || text[i] == ',')) ++i;
    if (i >= stop) break;
    size_t value = 0;
    size_t digits = 0;
    while (i < stop && text[i] >= '0' && text[i] <= '9') {
      if (value > (std::numeric_limits<size_t>::max() - 9) / 10) return false;
      value = value * 10 + size_t(text[i] - '0');
      ++i;
      ++digits;
    }
    if (i < stop && text[i] == 'L') ++i;  // Python 2 long suffix
    if (digits == 0) return false;
    shape.push_back(value);
  }
  return true;
}

void swapElements(std::vector<uint8_t>& bytes, size_t item) {
  if (item <= 1) return;
  for (size_t i = 0; i + item <= bytes.size(); i += item) std::reverse(&bytes[i], &bytes[i] + item);
}

template <class T>
void writeTyped(const std::string& path, const std::vector<size_t>& shape, const T* data,
                const char* descr) {
  size_t count = 1;
  for (size_t d : shape) count *= d;
  std::string dict = "{'descr': '" + std::string(descr) + "', 'fortran_order': False, 'shape': " +
                     shapeText(shape) + ", }";
  const size_t preamble = kMagicBytes + 2 + 2;
  size_t total = preamble + dict.size() + 1;
  dict.append((64 - total % 64) % 64, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw Error(path + ": cannot write npy: shape header too long");
  OutputFile out(path);
  out.write(kMagic, kMagicBytes);
  const uint8_t version[2] = {1, 0};
  out.write(version, 2);
  const uint8_t length[2] = {uint8_t(dict.size() & 0xff), uint8_t(dict.size() >> 8)};
  out.write(length, 2);
  out.text(dict);
  if (ply::hostIsLittleEndian() || sizeof(T) == 1) {
    out.write(data, count * sizeof(T));
  } else {
    std::vector<uint8_t> bytes(count * sizeof(T));
    std::memcpy(bytes.data(), data, bytes.size());
    swapElements(bytes, sizeof(T));
    out.write(bytes.data(), bytes.size());
  }
  out.close();
}

template <class T>
std::vector<T> typedCopy(const NpyArray& array, const char* wanted) {
  if (array.dtype != wanted)
    throw Error((array.path.empty() ? std::string("npy array") : array.path) + ": dtype is " +
                array.dtype + ", expected " + wanted);
  std::vector<T> values(array.bytes.size() / sizeof(T));
  std::memcpy(values.data(), array.bytes.data(), values.size() * sizeof(T));
  if (!ply::hostIsLittleEndian() && sizeof(T) > 1)
    for (auto& v : values) {
      auto* b = reinterpret_cast<uint8_t*>(&v);
      std::reverse(b, b + sizeof(T));
    }
  return values;
}

}  // namespace

size_t NpyArray::elementCount() const {
  size_t count = 1;
  for (size_t d : shape) count *= d;
  return count;
}

std::vector<float> NpyArray::asFloat() const { return typedCopy<float>(*this, "<f4"); }
std::vector<int32_t> NpyArray::asInt32() const { return typedCopy<int32_t>(*this, "<i4"); }
std::vector<uint8_t> NpyArray::asUint8() const { return typedCopy<uint8_t>(*this, "|u1"); }

NpyArray readNpy(const std::string& path) {
  InputFile file(path);
  uint8_t preamble[8];
  if (file.read(preamble, 8) != 8 || std::memcmp(preamble, kMagic, kMagicBytes) != 0)
    file.fail("not a NumPy .npy file (bad magic)");
  const int major = preamble[6];
  size_t header_bytes = 0;
  if (major == 1) {
    uint8_t b[2];
    file.readExact(b, 2, "truncated npy header");
    header_bytes = size_t(b[0]) | size_t(b[1]) << 8;
  } else if (major == 2 || major == 3) {
    uint8_t b[4];
    file.readExact(b, 4, "truncated npy header");
    header_bytes = size_t(b[0]) | size_t(b[1]) << 8 | size_t(b[2]) << 16 | size_t(b[3]) << 24;
  } else {
    file.fail("unsupported npy format version " + std::to_string(major));
  }
  if (header_bytes > file.remaining()) file.fail("truncated npy header");
  std::string dict(header_bytes, '\0');
  file.readExact(dict.data(), header_bytes, "truncated npy header");
  while (!dict.empty() && (dict.back() == '\n' || dict.back() == ' ' || dict.back() == '\0')) dict.pop_back();
  if (dict.empty() || dict.front() != '{' || dict.back() != '}')
    file.fail("malformed npy header (not a dict): " + dict.substr(0, 80));

  NpyArray array;
  array.path = path;
  std::string descr, fortran, shape;
  if (!dictValue(dict, "descr", descr) || !dictValue(dict, "fortran_order", fortran) ||
      !dictValue(dict, "shape", shape))
    file.fail("malformed npy header (needs descr, fortran_order and shape): " + dict);
  if (fortran == "True") file.fail("npy array is in Fortran order; only C order is supported");
  if (fortran != "False") file.fail("malformed npy header: fortran_order is '" + fortran + "'");
  if (!parseShape(shape, array.shape)) file.fail("malformed npy header: shape is '" + shape + "'");

  size_t item = 0;
  bool big_endian = false;
  if (descr == "<f4" || descr == ">f4") {
    array.dtype = "<f4", item = 4, big_endian = descr[0] == '>';
  } else if (descr == "<i4" || descr == ">i4") {
    array.dtype = "<i4", item = 4, big_endian = descr[0] == '>';
  } else if (descr == "|u1" || descr == "u1" || descr == "<u1" || descr == ">u1" || descr == "|b1") {
    // numpy bool arrays are one byte per value, 0 or 1: read as uint8.
    array.dtype = "|u1", item = 1;
  } else {
    file.fail("unsupported npy dtype '" + descr + "' (supported: <f4, <i4, |u1)");
  }

  size_t count = 1;
  for (size_t d : array.shape) {
    if (d != 0 && count > std::numeric_limits<size_t>::max() / d / item)
      file.fail("npy shape " + shape + " is too large");
    count *= d;
  }
  const uint64_t data_bytes = uint64_t(count) * item;
  if (data_bytes > file.remaining())
    file.fail("truncated npy data: shape " + shape + " needs " + std::to_string(data_bytes) +
              " bytes but only " + std::to_string(file.remaining()) + " follow the header");
  if (data_bytes < file.remaining())
    file.fail("npy data is " + std::to_string(file.remaining()) + " bytes but shape " + shape +
              " needs " + std::to_string(data_bytes) + " (header/data size mismatch)");
  array.bytes.resize(size_t(data_bytes));
  file.readExact(array.bytes.data(), array.bytes.size(), "truncated npy data");
  if (big_endian) swapElements(array.bytes, item);  // bytes are kept little endian
  return array;
}

void writeNpy(const std::string& path, const std::vector<size_t>& shape, const float* data) {
  writeTyped(path, shape, data, "<f4");
}
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const int32_t* data) {
  writeTyped(path, shape, data, "<i4");
}
void writeNpy(const std::string& path, const std::vector<size_t>& shape, const uint8_t* data) {
  writeTyped(path, shape, data, "|u1");
}

}  // namespace nvd::io
