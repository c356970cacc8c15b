// Shafts: a stepped solid of revolution about Z built from one half-profile in the XZ plane
// (x = radius, z = axial position). Steps, tapers (cones), shoulder rounds (tori), end
// chamfers (cones), domed ends (spheres), grooves and centre drills all live in the
// profile; keyways, cross holes and wrench flats are cut afterwards.
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <gce_MakeCirc.hxx>
#include <gp_Circ.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Ax2.hxx>
#include <vector>

#include "synth/cut_tools.h"
#include "synth/families.h"
#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {
const gp_Dir kZ(0, 0, 1);
const double kInvSqrt2 = 1.0 / std::sqrt(2.0);
const double kDrillPointTan = std::tan(59.0 * M_PI / 180.0);

// Half-profile in (radius, z) drawn as one closed wire.
class HalfProfile {
 public:
  void startAt(double r, double z) { current_ = start_ = gp_Pnt(r, 0, z); }
  double r() const { return current_.X(); }
  double z() const { return current_.Z(); }
  void lineTo(double r, double z) {
    const gp_Pnt next(r, 0, z);
    if (next.Distance(current_) < 1e-7) return;
    wire_.Add(BRepBuilderAPI_MakeEdge(current_, next).Edge());
    current_ = next;
  }
  // Arc through a midpoint. The circle from three points is rebuilt with its axis exactly
  // normal to the profile plane: the revolution becomes a torus or sphere only when the
  // circle's plane contains the axis, and a rounding-level tilt gives a swept B-spline-like
  // surface of revolution instead.
  void arcTo(double rMid, double zMid, double r, double z) {
    const gp_Pnt middle(rMid, 0, zMid), next(r, 0, z);
    const gp_Circ fitted = gce_MakeCirc(current_, middle, next).Value();
    const gp_Pnt c = fitted.Location();
    const gp_Pnt centre(c.X(), 0, c.Z());
    const double radius = 0.5 * (centre.Distance(current_) + centre.Distance(next));
    const gp_Dir normal(0, fitted.Axis().Direction().Y() > 0 ? 1 : -1, 0);
    const gp_Circ circle(gp_Ax2(centre, normal, gp_Dir(1, 0, 0)), radius);
    wire_.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(circle, current_, next, Standard_True).Value()).Edge());
    current_ = next;
  }
  TopoDS_Shape revolve() {
    lineTo(start_.X(), start_.Z());
    if (!wire_.IsDone()) throw GenerationFailed("shaft profile wire failed");
    BRepBuilderAPI_MakeFace face(wire_.Wire(), Standard_True);
    if (!face.IsDone()) throw GenerationFailed("shaft profile face failed");
    BRepPrimAPI_MakeRevol revol(face.Face(), gp_Ax1(gp_Pnt(0, 0, 0), kZ), 2 * M_PI);
    if (!revol.IsDone()) throw GenerationFailed("shaft revolution failed");
    return revol.Shape();
  }

 private:
  gp_Pnt current_, start_;
  BRepBuilderAPI_MakeWire wire_;
};

enum class EndStyle { Plain, Chamfer, Round, Dome, CentreDrill };

struct Section {
  double radius, length, z0;
};

}  // namespace

BuiltPart buildShaft(SeededRandom& rng) {
  const int count = rng.integer(2, 5);
  std::vector<Section> sections;
  double z = 0;
  double previous = 0;
  for (int i = 0; i < count; ++i) {
    double r = rng.uniform(5, 30);
    if (i > 0 && std::abs(r - previous) < 2.0) r = previous + (r >= previous ? 2.0 : -2.0);
    if (r < 4.0) r = previous + 2.0;
    const double length = rng.uniform(8, 55);
    sections.push_back({r, length, z});
    z += length;
    previous = r;
  }
  const double total = z;
  double smallest = sections[0].radius;
  for (const Section& s : sections) smallest = std::min(smallest, s.radius);
  const bool hollow = rng.chance(0.15);
  const double bore = hollow ? rng.uniform(0.3, 0.7) * smallest : 0.0;

  // Height of a spherical end cap of radius domeRatio * r on a cylinder of radius r.
  auto capHeight = [](double r, double domeRatio) {
    const double R = domeRatio * r;
    return R - std::sqrt(R * R - r * r);
  };
  const double bottomDome = rng.uniform(1.05, 2.0), topDome = rng.uniform(1.05, 2.0);
  auto endStyle = [&](const Section& s, double domeRatio) {
    const double u = rng.unit();
    if (u < 0.3) return EndStyle::Chamfer;
    if (u < 0.45) return EndStyle::Round;
    if (u < 0.65 && !hollow && capHeight(s.radius, domeRatio) < 0.3 * s.length) return EndStyle::Dome;
    if (u < 0.8 && !hollow) return EndStyle::CentreDrill;
    return EndStyle::Plain;
  };
  const EndStyle bottomStyle = endStyle(sections.front(), bottomDome);
  const EndStyle topStyle = endStyle(sections.back(), topDome);

  // Bottom end, drawn from the axis (or bore) outwards at z = 0.
  const Section& first = sections.front();
  const double edgeRoom = 0.3 * std::min(first.length, first.radius - bore);
  HalfProfile profile;
  if (bottomStyle == EndStyle::CentreDrill) {
    const double drill = rng.uniform(0.12, 0.25) * first.radius;
    const double depth = rng.uniform(0.3, 0.6) * std::min(first.length, 2 * first.radius);
    profile.startAt(0, depth + drill / kDrillPointTan);
    profile.lineTo(drill, depth);
    profile.lineTo(drill, 0);
  } else if (bottomStyle == EndStyle::Dome) {
    profile.startAt(0, 0);
  } else {
    profile.startAt(bore, 0);
  }
  const double c0 = rng.uniform(0.3, 1.0) * edgeRoom;
  if (bottomStyle == EndStyle::Chamfer) {
    profile.lineTo(first.radius - c0, 0);
    profile.lineTo(first.radius, c0);
  } else if (bottomStyle == EndStyle::Round) {
    profile.lineTo(first.radius - c0, 0);
    profile.arcTo(first.radius - c0 + c0 * kInvSqrt2, c0 - c0 * kInvSqrt2, first.radius, c0);
  } else if (bottomStyle == EndStyle::Dome) {
    // Spherical cap of radius R centred on the axis, meeting the cylinder at height h.
    const double R = bottomDome * first.radius;
    const double h = capHeight(first.radius, bottomDome);
    const double a = 0.5 * std::asin(first.radius / R);  // half the cap angle, for a midpoint
    profile.arcTo(R * std::sin(a), R - R * std::cos(a), first.radius, h);
  } else {
    profile.lineTo(first.radius, 0);
  }

  // Sections and the transitions between them.
  int grooveSection = -1;
  for (int i = 0; i < count; ++i) {
    const Section& s = sections[size_t(i)];
    const double end = s.z0 + s.length;
    // Groove in the middle of a long section: transitions and end treatments each use less
    // than 0.3 of a section's length, the groove stays within [0.34, 0.66].
    if (grooveSection < 0 && s.length > 14 && rng.chance(0.3)) {
      const double width = rng.uniform(0.08, 0.15) * s.length;
      const double centre = s.z0 + rng.uniform(0.42, 0.58) * s.length;
      const bool roundBottom = rng.chance(0.5);
      const double depth = roundBottom ? 0.5 * width : std::min(rng.uniform(0.08, 0.2) * s.radius, 0.45 * width);
      if (depth > 0.4 && s.radius - depth > bore + 1.5 && centre - 0.5 * width > profile.z() + 0.5) {
        grooveSection = i;
        profile.lineTo(s.radius, centre - 0.5 * width);
        if (roundBottom) {  // round-bottomed (torus) groove
          const double half = 0.5 * width;
          profile.arcTo(s.radius - half, centre, s.radius, centre + half);
        } else {
          profile.lineTo(s.radius - depth, centre - 0.5 * width);
          profile.lineTo(s.radius - depth, centre + 0.5 * width);
          profile.lineTo(s.radius, centre + 0.5 * width);
        }
      }
    }
    if (i + 1 == count) break;
    const Section& n = sections[size_t(i + 1)];
    const double room = 0.3 * std::min({s.length, n.length, std::abs(n.radius - s.radius)});
    const double t = rng.unit();
    if (t < 0.2) {  // taper: a cone from this radius to the next
      const double taper = rng.uniform(0.12, 0.28) * n.length;
      profile.lineTo(s.radius, end);
      profile.lineTo(n.radius, end + taper);
      continue;
    }
    const bool roundRoot = rng.chance(0.5);
    const bool chamferTop = rng.chance(0.45);
    const double f = rng.uniform(0.4, 1.0) * room;
    const double c = rng.uniform(0.4, 1.0) * room;
    if (n.radius > s.radius) {  // step up: concave root at (s.radius, end)
      if (roundRoot) {
        profile.lineTo(s.radius, end - f);
        profile.arcTo(s.radius + f - f * kInvSqrt2, end - f + f * kInvSqrt2, s.radius + f, end);
      } else {
        profile.lineTo(s.radius, end);
      }
      if (chamferTop) {
        profile.lineTo(n.radius - c, end);
        profile.lineTo(n.radius, end + c);
      } else {
        profile.lineTo(n.radius, end);
      }
    } else {  // step down: convex edge at (s.radius, end), concave root at (n.radius, end)
      if (chamferTop) {
        profile.lineTo(s.radius, end - c);
        profile.lineTo(s.radius - c, end);
      } else {
        profile.lineTo(s.radius, end);
      }
      if (roundRoot) {
        profile.lineTo(n.radius + f, end);
        profile.arcTo(n.radius + f - f * kInvSqrt2, end + f - f * kInvSqrt2, n.radius, end + f);
      } else {
        profile.lineTo(n.radius, end);
      }
    }
  }

  // Top end at z = total.
  const Section& last = sections.back();
  const double topRoom = 0.3 * std::min(last.length, last.radius - bore);
  const double c1 = rng.uniform(0.3, 1.0) * topRoom;
  if (topStyle == EndStyle::Chamfer) {
    profile.lineTo(last.radius, total - c1);
    profile.lineTo(last.radius - c1, total);
  } else if (topStyle == EndStyle::Round) {
    profile.lineTo(last.radius, total - c1);
    profile.arcTo(last.radius - c1 + c1 * kInvSqrt2, total - c1 + c1 * kInvSqrt2, last.radius - c1, total);
  } else if (topStyle == EndStyle::Dome) {
    const double R = topDome * last.radius;
    const double h = capHeight(last.radius, topDome);
    const double a = 0.5 * std::asin(last.radius / R);
    profile.lineTo(last.radius, total - h);
    profile.arcTo(R * std::sin(a), total - R + R * std::cos(a), 0, total);
  } else {
    profile.lineTo(last.radius, total);
  }
  if (topStyle == EndStyle::CentreDrill) {
    const double drill = rng.uniform(0.12, 0.25) * last.radius;
    const double depth = rng.uniform(0.3, 0.6) * std::min(last.length, 2 * last.radius);
    profile.lineTo(drill, total);
    profile.lineTo(drill, total - depth);
    profile.lineTo(0, total - depth - drill / kDrillPointTan);
  } else if (topStyle != EndStyle::Dome) {
    profile.lineTo(bore, total);
  }
  SolidBuilder part(profile.revolve());

  // Cut features on sections that kept their plain cylinder.
  for (int i = 0; i < count; ++i) {
    const Section& s = sections[size_t(i)];
    if (i == grooveSection || s.length < 12) continue;
    const double zc = s.z0 + 0.5 * s.length;
    const double u = rng.unit();
    if (u < 0.3) {  // keyway on +X
      const double width = rng.uniform(0.25, 0.4) * s.radius;
      const double depth = rng.uniform(0.12, 0.25) * s.radius;
      const double length = rng.uniform(0.3, 0.45) * s.length;
      if (s.radius - depth > bore + 1.5)
        part.cut(makeSlotTool(gp_Ax2(gp_Pnt(s.radius, 0, zc), gp_Dir(1, 0, 0), kZ), length, width, depth));
    } else if (u < 0.5) {  // cross hole along Y
      const double r = rng.uniform(0.12, 0.3) * s.radius;
      part.cut(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, -s.radius - 1, zc), gp_Dir(0, 1, 0)), r,
                                        2 * s.radius + 2)
                   .Shape());
    } else if (u < 0.65) {  // wrench flats on +/-Y
      const double depth = rng.uniform(0.08, 0.18) * s.radius;
      const double length = rng.uniform(0.3, 0.4) * s.length;
      if (s.radius - depth > bore + 1.5)
        for (double side : {1.0, -1.0})
          part.cut(makeSlabTool(gp_Ax2(gp_Pnt(0, side * s.radius, zc), gp_Dir(0, side, 0), kZ), length,
                                2 * s.radius + 2, depth));
    }
  }
  return part.result();
}

}  // namespace nvd::synth
