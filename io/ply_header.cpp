#include <algorithm>

#include "io/ply_format.h"
#include "io/text_tokens.h"

namespace nvd::io::ply {

size_t typeBytes(Type type) {
  switch (type) {
    case Type::Int8: case Type::Uint8: return 1;
    case Type::Int16: case Type::Uint16: return 2;
    case Type::Int32: case Type::Uint32: case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 0;
}

bool typeIsInteger(Type type) { return type != Type::Float32 && type != Type::Float64; }

const char* typeName(Type type) {
  switch (type) {
    case Type::Int8: return "char";
    case Type::Uint8: return "uchar";
    case Type::Int16: return "short";
    case Type::Uint16: return "ushort";
    case Type::Int32: return "int";
    case Type::Uint32: return "uint";
    case Type::Float32: return "float";
    case Type::Float64: return "double";
  }
  return "?";
}

namespace {

bool parseType(std::string_view word, Type& type) {
  struct Named { const char* name; Type type; };
  static const Named names[] = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::Uint8},
      {"uint8", Type::Uint8},   {"short", Type::Int16},     {"int16", Type::Int16},
      {"ushort", Type::Uint16}, {"uint16", Type::Uint16},   {"int", Type::Int32},
      {"int32", Type::Int32},   {"uint", Type::Uint32},     {"uint32", Type::Uint32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64},
      {"float64", Type::Float64}};
  for (const auto& n : names)
    if (word == n.name) {
      type = n.type;
      return true;
    }
  return false;
}

}  // namespace

bool Element::hasLists() const {
  return std::any_of(properties.begin(), properties.end(), [](const Property& p) { return p.is_list; });
}

size_t Element::recordBytes() const {
  size_t bytes = 0;
  for (const auto& p : properties) bytes += typeBytes(p.type);
  return bytes;
}

int Element::find(const std::string& property_name) const {
  for (size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property_name) return int(i);
  return -1;
}

const Element* Header::find(const std::string& element_name) const {
  for (const auto& e : elements)
    if (e.name == element_name) return &e;
  return nullptr;
}

Header readHeader(InputFile& file) {
  std::string_view line;
  if (!file.readLine(line) || line != "ply") file.fail("not a PLY file (first line is not 'ply')");
  Header header;
  bool have_format = false;
  std::vector<std::string_view> words;
  for (;;) {
    if (!file.readLine(line)) file.fail("PLY header has no end_header line (truncated header)");
    const std::string where = "PLY header line " + std::to_string(file.lineNumber());
    splitTokens(line, words);
    if (words.empty()) continue;
    const std::string_view keyword = words[0];
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (words.size() < 3) file.fail(where + ": malformed format line");
      if (words[1] == "ascii") header.encoding = PlyEncoding::Ascii;
      else if (words[1] == "binary_little_endian") header.encoding = PlyEncoding::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian") header.encoding = PlyEncoding::BinaryBigEndian;
      else file.fail(where + ": unknown PLY format '" + std::string(words[1]) + "'");
      have_format = true;
    } else if (keyword == "element") {
      int64_t count = -1;
      if (words.size() != 3 || !parseInt64(words[2], count) || count < 0)
        file.fail(where + ": malformed element line '" + std::string(line) + "'");
      Element element;
      element.name = std::string(words[1]);
      element.count = uint64_t(count);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) file.fail(where + ": property before any element");
      Property property;
      bool ok;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        ok = parseType(words[2], property.count_type) && parseType(words[3], property.type) &&
             typeIsInteger(property.count_type);
        property.name = std::string(words[4]);
      } else {
        ok = words.size() == 3 && parseType(words[1], property.type);
        property.name = std::string(words[2]);
      }
      if (!ok) file.fail(where + ": malformed or unknown property '" + std::string(line) + "'");
      Element& element = header.elements.back();
      if (!element.properties.empty() && !property.is_list) {
        const Property& last = element.properties.back();
        property.offset = last.offset + typeBytes(last.type);
      }
      element.properties.push_back(std::move(property));
    } else {
      file.fail(where + ": unknown keyword '" + std::string(keyword) + "'");
    }
  }
  if (!have_format) file.fail("PLY header has no format line");
  return header;
}

}  // namespace nvd::io::ply
