#include <algorithm>

#include "core/error.h"
#include "io/output_file.h"
#include "io/ply.h"
#include "io/ply_format.h"

namespace nvd::io {

namespace {

const char* formatName(PlyEncoding encoding) {
  switch (encoding) {
    case PlyEncoding::Ascii: return "ascii";
    case PlyEncoding::BinaryLittleEndian: return "binary_little_endian";
    case PlyEncoding::BinaryBigEndian: return "binary_big_endian";
  }
  return "";
}

// Accumulates binary records in file byte order and writes them in large blocks.
class RecordWriter {
 public:
  RecordWriter(OutputFile& out, PlyEncoding encoding)
      : out_(out), swap_((encoding == PlyEncoding::BinaryLittleEndian) != ply::hostIsLittleEndian()) {
    block_.reserve(kBlock + 64);
  }
  ~RecordWriter() = default;
  template <class T>
  void put(T value) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (swap_) std::reverse(bytes, bytes + sizeof(T));
    block_.insert(block_.end(), bytes, bytes + sizeof(T));
    if (block_.size() >= kBlock) flush();
  }
  void flush() {
    out_.write(block_.data(), block_.size());
    block_.clear();
  }

 private:
  static constexpr size_t kBlock = size_t(1) << 20;
  OutputFile& out_;
  bool swap_;
  std::vector<uint8_t> block_;
};

void checkPerPoint(const std::string& path, const char* what, size_t n, size_t points) {
  if (n != 0 && n != points)
    throw Error(path + ": cannot write PLY: " + what + " has " + std::to_string(n) +
                " entries for " + std::to_string(points) + " points");
}

}  // namespace

void writePlyPoints(const std::string& path, const PlyPoints& points) {
  writePlyPoints(path, points, PlyEncoding::BinaryLittleEndian);
}

void writePlyPoints(const std::string& path, const PlyPoints& points, PlyEncoding encoding) {
  const size_t n = points.points.size();
  checkPerPoint(path, "normals", points.normals.size(), n);
  std::vector<std::pair<std::string, const std::vector<int>*>> ints;
  for (const auto& [name, values] : points.int_props) {
    checkPerPoint(path, name.c_str(), values.size(), n);
    if (values.size() == n && n > 0) ints.emplace_back(name, &values);
  }
  const bool normals = !points.normals.empty();

  OutputFile out(path);
  std::string header = "ply\nformat " + std::string(formatName(encoding)) +
                       " 1.0\ncomment written by nvd\nelement vertex " + std::to_string(n) +
                       "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) header += "property float nx\nproperty float ny\nproperty float nz\n";
  for (const auto& property : ints) header += "property int " + property.first + "\n";
  header += "end_header\n";
  out.text(header);

  if (encoding == PlyEncoding::Ascii) {
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) {
        if (c) out.text(" ");
        out.number(points.points[i][c]);
      }
      if (normals)
        for (int c = 0; c < 3; ++c) {
          out.text(" ");
          out.number(points.normals[i][c]);
        }
      for (const auto& property : ints) {
        out.text(" ");
        out.number(int64_t((*property.second)[i]));
      }
      out.text("\n");
    }
  } else {
    RecordWriter records(out, encoding);
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) records.put(points.points[i][c]);
      if (normals)
        for (int c = 0; c < 3; ++c) records.put(points.normals[i][c]);
      for (const auto& property : ints) records.put(int32_t((*property.second)[i]));
    }
    records.flush();
  }
  out.close();
}

void writePlyMesh(const std::string& path, const TriangleMesh& mesh) {
  writePlyMesh(path, mesh, PlyEncoding::BinaryLittleEndian);
}

void writePlyMesh(const std::string& path, const TriangleMesh& mesh, PlyEncoding encoding) {
  OutputFile out(path);
  out.text("ply\nformat " + std::string(formatName(encoding)) +
           " 1.0\ncomment written by nvd\nelement vertex " + std::to_string(mesh.vertices.size()) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
           std::to_string(mesh.triangles.size()) +
           "\nproperty list uchar int vertex_indices\nend_header\n");
  if (encoding == PlyEncoding::Ascii) {
    for (const auto& v : mesh.vertices) {
      out.number(v.x());
      out.text(" ");
      out.number(v.y());
      out.text(" ");
      out.number(v.z());
      out.text("\n");
    }
    for (const auto& t : mesh.triangles) {
      out.text("3");
      for (int c = 0; c < 3; ++c) {
        out.text(" ");
        out.number(int64_t(t[c]));
      }
      out.text("\n");
    }
  } else {
    RecordWriter records(out, encoding);
    for (const auto& v : mesh.vertices)
      for (int c = 0; c < 3; ++c) records.put(v[c]);
    for (const auto& t : mesh.triangles) {
      records.put(uint8_t(3));
      for (int c = 0; c < 3; ++c) records.put(int32_t(t[c]));
    }
    records.flush();
  }
  out.close();
}

}  // namespace nvd::io
