#include "io/stl.h"

#include <cstring>
#include <Eigen/Geometry>
#include <unordered_map>

#include "core/error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "io/ply_format.h"
#include "io/text_tokens.h"

namespace nvd::io {

namespace {

// Merges corners with bit-identical coordinates (+0 and -0 treated alike).
class VertexWelder {
 public:
  explicit VertexWelder(TriangleMesh& mesh) : mesh_(mesh) {}
  int add(float x, float y, float z) {
    Key key{bits(x), bits(y), bits(z)};
    auto [it, inserted] = index_.try_emplace(key, int(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.emplace_back(x, y, z);
    return it->second;
  }
  void reserve(size_t corners) { index_.reserve(corners / 4); }

 private:
  struct Key {
    uint32_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
      h ^= (h >> 29) ^ (uint64_t(k.y) * 0xBF58476D1CE4E5B9ull);
      h ^= (h >> 31) ^ (uint64_t(k.z) * 0x94D049BB133111EBull);
      return size_t(h ^ (h >> 32));
    }
  };
  static uint32_t bits(float v) {
    if (v == 0.0f) v = 0.0f;
    uint32_t b;
    std::memcpy(&b, &v, 4);
    return b;
  }
  TriangleMesh& mesh_;
  std::unordered_map<Key, int, KeyHash> index_;
};

float littleEndianFloat(const uint8_t* p) {
  return float(ply::decodeScalar(p, ply::Type::Float32, !ply::hostIsLittleEndian()));
}

TriangleMesh readBinary(InputFile& file, uint32_t triangles) {
  TriangleMesh mesh;
  mesh.triangles.reserve(triangles);
  VertexWelder welder(mesh);
  welder.reserve(size_t(triangles) * 3);
  std::vector<uint8_t> block(50 * 65536);
  uint32_t done = 0;
  while (done < triangles) {
    const uint32_t n = std::min<uint32_t>(65536, triangles - done);
    file.readExact(block.data(), size_t(n) * 50, "truncated binary STL");
    for (uint32_t t = 0; t < n; ++t) {
      const uint8_t* record = block.data() + size_t(t) * 50 + 12;  // skip the facet normal
      int corner[3];
      for (int c = 0; c < 3; ++c)
        corner[c] = welder.add(littleEndianFloat(record + 12 * c), littleEndianFloat(record + 12 * c + 4),
                               littleEndianFloat(record + 12 * c + 8));
      mesh.triangles.emplace_back(corner[0], corner[1], corner[2]);
    }
    done += n;
  }
  return mesh;
}

TriangleMesh readAscii(InputFile& file) {
  TriangleMesh mesh;
  VertexWelder welder(mesh);
  std::vector<std::string_view> tokens;
  std::vector<int> loop;
  std::string_view line;
  bool in_solid = false, in_loop = false, ended = false;
  while (file.readLine(line)) {
    splitTokens(line, tokens);
    if (tokens.empty()) continue;
    const std::string where = "line " + std::to_string(file.lineNumber());
    const std::string_view word = tokens[0];
    if (word == "solid") {
      in_solid = true;
      ended = false;
    } else if (word == "endsolid") {
      in_solid = false;
      ended = true;
    } else if (!in_solid) {
      file.fail(where + ": ascii STL has '" + std::string(word) + "' outside solid ... endsolid");
    } else if (word == "outer") {
      in_loop = true;
      loop.clear();
    } else if (word == "vertex") {
      if (!in_loop) file.fail(where + ": vertex outside an outer loop");
      float v[3];
      if (tokens.size() < 4) file.fail(where + ": vertex needs x y z (truncated or malformed)");
      for (int c = 0; c < 3; ++c)
        if (!parseFloat(tokens[size_t(c) + 1], v[c]))
          file.fail(where + ": '" + std::string(tokens[size_t(c) + 1]) + "' is not a number");
      loop.push_back(welder.add(v[0], v[1], v[2]));
    } else if (word == "endloop") {
      if (loop.size() < 3)
        file.fail(where + ": facet has " + std::to_string(loop.size()) + " vertices; it needs at least 3");
      for (size_t k = 1; k + 1 < loop.size(); ++k) mesh.triangles.emplace_back(loop[0], loop[k], loop[k + 1]);
      in_loop = false;
    } else if (word != "facet" && word != "endfacet") {
      file.fail(where + ": unexpected '" + std::string(word) + "' in ascii STL");
    }
  }
  if (!ended || in_loop) file.fail("truncated ascii STL: the file ends before endsolid");
  return mesh;
}

// Text STL has no control bytes other than whitespace (bytes >= 128 may be UTF-8 in the
// solid's name); binary data nearly always has zero bytes within its first kilobyte, e.g. the
// high bytes of the triangle count at offset 80.
bool looksLikeText(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char bytes[1024];
  const size_t n = std::fread(bytes, 1, sizeof bytes, f);
  std::fclose(f);
  for (size_t i = 0; i < n; ++i)
    if (bytes[i] < 32 && bytes[i] != '\n' && bytes[i] != '\r' && bytes[i] != '\t' && bytes[i] != '\f')
      return false;
  return true;
}

Vec3f facetNormal(const TriangleMesh& mesh, const Eigen::Vector3i& t) {
  const Vec3f a = mesh.vertices[size_t(t[0])], b = mesh.vertices[size_t(t[1])], c = mesh.vertices[size_t(t[2])];
  const Vec3f n = (b - a).cross(c - a);
  const float length = n.norm();
  return length > 0 ? Vec3f(n / length) : Vec3f::Zero();
}

void checkIndices(const std::string& path, const TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || size_t(t[c]) >= mesh.vertices.size())
        throw Error(path + ": cannot write STL: face index out of range (" + std::to_string(t[c]) + ")");
}

}  // namespace

namespace {

struct StlPreamble {
  uint64_t size = 0;
  size_t got = 0;          // bytes of the 84-byte binary preamble present
  uint32_t triangles = 0;  // binary count field (valid when got == 84)
  bool binary_size = false, starts_solid = false;
};

StlPreamble readPreamble(InputFile& file) {
  StlPreamble p;
  p.size = file.size();
  uint8_t header[84] = {};
  p.got = file.read(header, size_t(std::min<uint64_t>(p.size, 84)));
  if (p.got == 84) {
    p.triangles = uint32_t(header[80]) | uint32_t(header[81]) << 8 | uint32_t(header[82]) << 16 |
                  uint32_t(header[83]) << 24;
    p.binary_size = p.size == 84 + 50 * uint64_t(p.triangles);
  }
  size_t lead = 0;
  while (lead < p.got && (header[lead] == ' ' || header[lead] == '\t' || header[lead] == '\r' || header[lead] == '\n'))
    ++lead;
  p.starts_solid = p.got - lead >= 5 && std::memcmp(header + lead, "solid", 5) == 0;
  return p;
}

}  // namespace

bool stlIsAscii(const std::string& path) {
  InputFile file(path);
  const StlPreamble p = readPreamble(file);
  return !p.binary_size && p.starts_solid && looksLikeText(path);
}

TriangleMesh readStl(const std::string& path) {
  InputFile file(path);
  const StlPreamble p = readPreamble(file);
  if (p.binary_size) {
    if (p.triangles == 0) file.fail("binary STL has no triangles");
    return readBinary(file, p.triangles);
  }
  if (p.starts_solid && looksLikeText(path)) {
    InputFile text(path);
    return readAscii(text);
  }
  if (p.got < 84)
    file.fail("truncated binary STL: " + std::to_string(p.size) + " bytes, less than the 84-byte header");
  const uint64_t expected = 84 + 50 * uint64_t(p.triangles);
  if (p.size < expected)
    file.fail("truncated binary STL: header declares " + std::to_string(p.triangles) + " triangles (" +
              std::to_string(expected) + " bytes) but the file has " + std::to_string(p.size) + " bytes");
  file.fail("header/count mismatch: binary STL header declares " + std::to_string(p.triangles) + " triangles (" +
            std::to_string(expected) + " bytes) but the file has " + std::to_string(p.size) + " bytes");
}

void writeStlBinary(const std::string& path, const TriangleMesh& mesh) {
  checkIndices(path, mesh);
  OutputFile out(path);
  char header[80] = {};
  std::snprintf(header, sizeof header, "binary STL written by nvd");
  out.write(header, 80);
  std::vector<uint8_t> record;
  auto put32 = [&record](uint32_t v) {
    for (int b = 0; b < 4; ++b) record.push_back(uint8_t(v >> (8 * b)));
  };
  auto putFloat = [&put32](float f) {
    uint32_t v;
    std::memcpy(&v, &f, 4);
    put32(v);
  };
  put32(uint32_t(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Vec3f n = facetNormal(mesh, t);
    for (int c = 0; c < 3; ++c) putFloat(n[c]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) putFloat(mesh.vertices[size_t(t[k])][c]);
    record.push_back(0);
    record.push_back(0);
    if (record.size() > (size_t(1) << 20)) {
      out.write(record.data(), record.size());
      record.clear();
    }
  }
  out.write(record.data(), record.size());
  out.close();
}

void writeStlAscii(const std::string& path, const TriangleMesh& mesh) {
  checkIndices(path, mesh);
  OutputFile out(path);
  out.text("solid nvd\n");
  auto triple = [&out](const Vec3f& v) {
    for (int c = 0; c < 3; ++c) {
      out.text(" ");
      out.number(v[c]);
    }
    out.text("\n");
  };
  for (const auto& t : mesh.triangles) {
    out.text("  facet normal");
    triple(facetNormal(mesh, t));
    out.text("    outer loop\n");
    for (int k = 0; k < 3; ++k) {
      out.text("      vertex");
      triple(mesh.vertices[size_t(t[k])]);
    }
    out.text("    endloop\n  endfacet\n");
  }
  out.text("endsolid nvd\n");
  out.close();
}

}  // namespace nvd::io
