#pragma once
// PLY header model shared by the PLY reader and writer (internal to nvd_io).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/input_file.h"
#include "io/ply.h"

namespace nvd::io::ply {

enum class Type { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

size_t typeBytes(Type type);
bool typeIsInteger(Type type);
const char* typeName(Type type);

struct Property {
  std::string name;
  Type type = Type::Float32;     // value type (element type for lists)
  bool is_list = false;
  Type count_type = Type::Uint8; // lists only
  size_t offset = 0;             // byte offset inside a fixed-size binary record
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  bool hasLists() const;
  size_t recordBytes() const;    // only meaningful when !hasLists()
  int find(const std::string& property_name) const;  // -1 if absent
};

struct Header {
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<Element> elements;
  const Element* find(const std::string& element_name) const;
};

// Reads through end_header; the file is left at the first body byte.
Header readHeader(InputFile& file);

inline bool hostIsLittleEndian() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// Decodes one scalar stored in the file's byte order (`swap` = differs from the host).
inline double decodeScalar(const uint8_t* p, Type type, bool swap) {
  uint8_t b[8] = {};
  const size_t n = typeBytes(type);
  if (swap)
    for (size_t i = 0; i < n; ++i) b[i] = p[n - 1 - i];
  else
    std::memcpy(b, p, n);
  switch (type) {
    case Type::Int8: { int8_t v; std::memcpy(&v, b, 1); return v; }
    case Type::Uint8: return b[0];
    case Type::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
    case Type::Uint16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
    case Type::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
    case Type::Uint32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
    case Type::Float32: { float v; std::memcpy(&v, b, 4); return v; }
    case Type::Float64: { double v; std::memcpy(&v, b, 8); return v; }
  }
  return 0.0;
}

}  // namespace nvd::io::ply
