#pragma once
// The primitive types nvd knows, shared by the ground truth (cad/) and the reconstruction
// (fit/), so both speak of the same kinds with the same names in JSON and reports.
namespace nvd {

enum class SurfaceType { Plane, Cylinder, Cone, Sphere, Torus, Other };
enum class CurveType { Line, Circle, Ellipse, Other };

inline const char* surfaceTypeName(SurfaceType type) {
  static const char* names[] = {"plane", "cylinder", "cone", "sphere", "torus", "other"};
  return names[int(type)];
}

inline const char* curveTypeName(CurveType type) {
  static const char* names[] = {"line", "circle", "ellipse", "other"};
  return names[int(type)];
}

}  // namespace nvd
