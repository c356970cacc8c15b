#include "fit/topology/occ_geometry.h"

#include <GeomAPI_PointsToBSpline.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_Line.hxx>
#include <Geom_Plane.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <ElSLib.hxx>
#include <Precision.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pln.hxx>
#include <limits>
#include <algorithm>
#include <cmath>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_Lin.hxx>

namespace nvd::fit {

namespace {

gp_Pnt pnt(const Vec3d& v) { return gp_Pnt(v.x(), v.y(), v.z()); }
gp_Dir dir(const Vec3d& v) { return gp_Dir(v.x(), v.y(), v.z()); }
Vec3d vec(const gp_XYZ& p) { return Vec3d(p.X(), p.Y(), p.Z()); }

gp_Ax3 frameOf(const Surface& s) { return gp_Ax3(pnt(s.location), dir(s.axis), dir(s.x_direction)); }

// Parameter interval of a line p + t d inside the cube [-limit, limit]^3 (slab method).
bool lineInCube(const Vec3d& p, const Vec3d& d, double limit, double& t0, double& t1) {
  t0 = -1e9;
  t1 = 1e9;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (std::abs(p[a]) > limit) return false;
      continue;
    }
    double ta = (-limit - p[a]) / d[a], tb = (limit - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0;
}

}  // namespace

Handle(Geom_Surface) toOccSurface(const Surface& s) {
  const gp_Ax3 ax = frameOf(s);
  switch (s.type) {
    case SurfaceType::Plane: return new Geom_Plane(ax);
    case SurfaceType::Cylinder: return new Geom_CylindricalSurface(ax, s.radius);
    case SurfaceType::Cone: return new Geom_ConicalSurface(ax, s.semi_angle, 0.0);
    case SurfaceType::Sphere: return new Geom_SphericalSurface(ax, s.radius);
    case SurfaceType::Torus: return new Geom_ToroidalSurface(ax, s.radius, s.minor_radius);
    case SurfaceType::Other: break;
  }
  return nullptr;
}

Handle(Geom_Surface) toBoundedOccSurface(const Surface& s) {
  Handle(Geom_Surface) base = toOccSurface(s);
  const double reach = 2.0 + s.location.norm();  // covers the cube from wherever L is
  switch (s.type) {
    case SurfaceType::Plane: return new Geom_RectangularTrimmedSurface(base, -reach, reach, -reach, reach);
    case SurfaceType::Cylinder: return new Geom_RectangularTrimmedSurface(base, -reach, reach, false);
    case SurfaceType::Cone: return new Geom_RectangularTrimmedSurface(base, 0.0, 2.0 * reach, false);
    default: return base;
  }
}

Handle(Geom_Surface) toLocalOccSurface(const Surface& s, const std::vector<Vec3d>& support, double margin) {
  if (support.empty() || (s.type != SurfaceType::Plane && s.type != SurfaceType::Cylinder && s.type != SurfaceType::Cone))
    return toBoundedOccSurface(s);
  const gp_Ax3 ax = frameOf(s);
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const Vec3d& q : support) {
    const gp_Pnt P(q.x(), q.y(), q.z());
    double u = 0, v = 0;
    if (s.type == SurfaceType::Plane) ElSLib::Parameters(gp_Pln(ax), P, u, v);
    else if (s.type == SurfaceType::Cylinder) ElSLib::Parameters(gp_Cylinder(ax, s.radius), P, u, v);
    else ElSLib::Parameters(gp_Cone(ax, s.semi_angle, 0.0), P, u, v);
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  // A cone's nappe is the one its support lies on (ElSLib's v is signed along the generatrix).
  if (s.type == SurfaceType::Cone && v0 < 0 && v1 > 0) return toBoundedOccSurface(s);
  const bool positive_nappe = v0 >= 0;
  const double reach = 2.0 + s.location.norm();
  v0 = std::max(v0 - margin, -reach), v1 = std::min(v1 + margin, reach);
  if (s.type == SurfaceType::Cone) {
    if (positive_nappe) v0 = std::max(v0, 0.0);
    else v1 = std::min(v1, 0.0);
  }
  Handle(Geom_Surface) base = toOccSurface(s);
  if (s.type == SurfaceType::Plane) {
    u0 = std::max(u0 - margin, -reach), u1 = std::min(u1 + margin, reach);
    return new Geom_RectangularTrimmedSurface(base, u0, u1, v0, v1);
  }
  if (!(v1 > v0)) return toBoundedOccSurface(s);
  return new Geom_RectangularTrimmedSurface(base, v0, v1, false);
}

std::optional<Curve> fromOccCurve(const Handle(Geom_Curve)& input, double first, double last, double step,
                                  double limit) {
  Handle(Geom_Curve) curve = input;
  while (auto trimmed = Handle(Geom_TrimmedCurve)::DownCast(curve)) curve = trimmed->BasisCurve();
  Curve c;
  if (auto line = Handle(Geom_Line)::DownCast(curve)) {
    const gp_Lin l = line->Lin();
    c.type = CurveType::Line;
    c.location = vec(l.Location().XYZ());
    c.direction = vec(l.Direction().XYZ());
    double t0, t1;
    if (!lineInCube(c.location, c.direction, limit, t0, t1)) return std::nullopt;
    c.first = std::max(first, t0);
    c.last = std::min(last, t1);
    if (!(c.last > c.first)) return std::nullopt;
    // Move the origin to the middle of the range, so parameters stay small.
    const double mid = 0.5 * (c.first + c.last);
    c.location += mid * c.direction;
    c.first -= mid;
    c.last -= mid;
    return c;
  }
  if (auto circle = Handle(Geom_Circle)::DownCast(curve)) {
    const gp_Circ k = circle->Circ();
    c.type = CurveType::Circle;
    c.location = vec(k.Location().XYZ());
    c.direction = vec(k.Axis().Direction().XYZ());
    c.x_direction = vec(k.XAxis().Direction().XYZ());
    c.radius = k.Radius();
  } else if (auto ellipse = Handle(Geom_Ellipse)::DownCast(curve)) {
    const gp_Elips e = ellipse->Elips();
    c.type = CurveType::Ellipse;
    c.location = vec(e.Location().XYZ());
    c.direction = vec(e.Axis().Direction().XYZ());
    c.x_direction = vec(e.XAxis().Direction().XYZ());
    c.radius = e.MajorRadius();
    c.minor_radius = e.MinorRadius();
  } else {
    c.type = CurveType::Other;
    double a = std::max(first, curve->FirstParameter()), b = std::min(last, curve->LastParameter());
    if (Precision::IsInfinite(a) || Precision::IsInfinite(b) || !(b > a)) return std::nullopt;
    // Sample finely in parameter, then keep points about `step` apart.
    const int n = 4000;
    Vec3d previous;
    for (int i = 0; i <= n; ++i) {
      const gp_Pnt p = curve->Value(a + (b - a) * i / n);
      const Vec3d v = vec(p.XYZ());
      if (v.cwiseAbs().maxCoeff() > limit) continue;
      if (c.samples.empty() || (v - previous).norm() >= step || i == n) {
        c.samples.push_back(v);
        previous = v;
      }
    }
    if (c.samples.size() < 2) return std::nullopt;
    c.first = 0;
    c.last = double(c.samples.size() - 1);
    return c;
  }
  c.first = first;
  c.last = last;
  if (Precision::IsInfinite(first) || Precision::IsInfinite(last) || last - first > 2 * M_PI) {
    c.first = 0;
    c.last = 2 * M_PI;
  }
  return c;
}

Handle(Geom_Curve) toOccCurve(const Curve& c) {
  switch (c.type) {
    case CurveType::Line: return new Geom_Line(pnt(c.location), dir(c.direction));
    case CurveType::Circle: return new Geom_Circle(gp_Ax2(pnt(c.location), dir(c.direction), dir(c.x_direction)), c.radius);
    case CurveType::Ellipse:
      return new Geom_Ellipse(gp_Ax2(pnt(c.location), dir(c.direction), dir(c.x_direction)), c.radius, c.minor_radius);
    case CurveType::Other: {
      TColgp_Array1OfPnt poles(1, int(c.samples.size()));
      for (size_t i = 0; i < c.samples.size(); ++i) poles.SetValue(int(i) + 1, pnt(c.samples[i]));
      GeomAPI_PointsToBSpline fit(poles, 1, 1);
      return fit.IsDone() ? Handle(Geom_Curve)(fit.Curve()) : Handle(Geom_Curve)();
    }
  }
  return nullptr;
}

}  // namespace nvd::fit
