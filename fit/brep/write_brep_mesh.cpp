#include "fit/brep/write_brep_mesh.h"

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <array>
#include <cstring>

#include "core/error.h"
#include "io/output_file.h"

namespace nvd::fit {

namespace {

// A well-spread colour per label (golden-ratio hue steps), grey for negative labels.
std::array<uint8_t, 3> labelColour(int label) {
  if (label < 0) return {160, 160, 160};
  const double hue = std::fmod(0.1 + 0.618033988749895 * label, 1.0) * 6.0;
  const int sector = int(hue);
  const double f = hue - sector, s = 0.65, v = 0.95;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector % 6) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  return {uint8_t(255 * r), uint8_t(255 * g), uint8_t(255 * b)};
}

template <class T>
void putLE(std::vector<uint8_t>& out, T value) {
  uint8_t bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const uint16_t probe = 1;
  if (*reinterpret_cast<const uint8_t*>(&probe) == 0) std::reverse(bytes, bytes + sizeof(T));
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

}  // namespace

BRepMesh triangulateBRep(const TopoDS_Shape& canonical, const CanonicalFrame& frame, double deflection) {
  BRepMesh out;
  if (canonical.IsNull()) return out;
  BRepMesh_IncrementalMesh mesher(canonical, deflection, Standard_False, 0.3, Standard_False);
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(canonical, TopAbs_FACE, faces);
  for (int f = 1; f <= faces.Extent(); ++f) {
    const TopoDS_Face face = TopoDS::Face(faces(f));
    TopLoc_Location location;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, location);
    if (tri.IsNull()) continue;
    const gp_Trsf trsf = location.Transformation();
    const int base = int(out.mesh.vertices.size());
    for (int n = 1; n <= tri->NbNodes(); ++n) {
      const gp_Pnt p = tri->Node(n).Transformed(trsf);
      out.mesh.vertices.push_back(frame.toUser(Vec3d(p.X(), p.Y(), p.Z())).cast<float>());
      out.vertex_face.push_back(f - 1);
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= tri->NbTriangles(); ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      if (reversed) std::swap(b, c);
      out.mesh.triangles.push_back(Eigen::Vector3i(base + a - 1, base + b - 1, base + c - 1));
    }
  }
  return out;
}

void writeBRepMeshPly(const std::string& path, const TopoDS_Shape& canonical, const CanonicalFrame& frame,
                      const std::vector<int>& face_labels, double deflection) {
  BRepMesh m;
  try {
    m = triangulateBRep(canonical, frame, deflection);
  } catch (const Standard_Failure& e) {
    throw Error(path + ": cannot triangulate the B-Rep: " + e.GetMessageString());
  }
  io::OutputFile out(path);
  out.text("ply\nformat binary_little_endian 1.0\ncomment written by nvd: B-Rep faces coloured by surface\n"
           "element vertex " + std::to_string(m.mesh.vertices.size()) +
           "\nproperty float x\nproperty float y\nproperty float z\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face " +
           std::to_string(m.mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n");
  std::vector<uint8_t> bytes;
  bytes.reserve(m.mesh.vertices.size() * 15 + m.mesh.triangles.size() * 13);
  for (size_t v = 0; v < m.mesh.vertices.size(); ++v) {
    for (int c = 0; c < 3; ++c) putLE(bytes, m.mesh.vertices[v][c]);
    const int face = m.vertex_face[v];
    const int label = face_labels.empty() ? face : (face < int(face_labels.size()) ? face_labels[face] : -1);
    for (uint8_t c : labelColour(label)) bytes.push_back(c);
  }
  for (const auto& t : m.mesh.triangles) {
    bytes.push_back(3);
    for (int c = 0; c < 3; ++c) putLE(bytes, int32_t(t[c]));
  }
  out.write(bytes.data(), bytes.size());
  out.close();
}

}  // namespace nvd::fit
