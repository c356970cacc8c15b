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

// 2 to 5 sections of differing radii, stacked from z = 0.
std::vector<Section> randomSections(SeededRandom& rng) {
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
  return sections;
}

// Height of a spherical end cap of radius dome_ratio * r on a cylinder of radius r.
double capHeight(double r, double dome_ratio) {
  const double R = dome_ratio * r;
  return R - std::sqrt(R * R - r * r);
}

// One end of the shaft: its style and, for a dome, the sphere's radius over the section's.
struct ShaftEnd {
  EndStyle style = EndStyle::Plain;
  double dome_ratio = 1;
};

EndStyle randomEndStyle(const Section& s, double dome_ratio, bool hollow, SeededRandom& rng) {
  const double u = rng.unit();
  if (u < 0.3) return EndStyle::Chamfer;
  if (u < 0.45) return EndStyle::Round;
  if (u < 0.65 && !hollow && capHeight(s.radius, dome_ratio) < 0.3 * s.length) return EndStyle::Dome;
  if (u < 0.8 && !hollow) return EndStyle::CentreDrill;
  return EndStyle::Plain;
}

// The bottom end, drawn from the axis (or bore) outwards at z = 0.
void drawBottomEnd(HalfProfile& profile, const Section& first, const ShaftEnd& end, double bore, SeededRandom& rng) {
  const double edgeRoom = 0.3 * std::min(first.length, first.radius - bore);
  if (end.style == EndStyle::CentreDrill) {
    const double drill = rng.uniform(0.12, 0.25) * first.radius;
    const double depth = rng.uniform(0.3, 0.6) * std::min(first.length, 2 * first.radius);
    profile.startAt(0, depth + drill / kDrillPointTan);
    profile.lineTo(drill, depth);
    profile.lineTo(drill, 0);
  } else if (end.style == EndStyle::Dome) {
    profile.startAt(0, 0);
  } else {
    profile.startAt(bore, 0);
  }
  const double c0 = rng.uniform(0.3, 1.0) * edgeRoom;
  if (end.style == EndStyle::Chamfer) {
    profile.lineTo(first.radius - c0, 0);
    profile.lineTo(first.radius, c0);
  } else if (end.style == EndStyle::Round) {
    profile.lineTo(first.radius - c0, 0);
    profile.arcTo(first.radius - c0 + c0 * kInvSqrt2, c0 - c0 * kInvSqrt2, first.radius, c0);
  } else if (end.style == EndStyle::Dome) {
    // Spherical cap of radius R centred on the axis, meeting the cylinder at height h.
    const double R = end.dome_ratio * first.radius;
    const double h = capHeight(first.radius, end.dome_ratio);
    const double a = 0.5 * std::asin(first.radius / R);  // half the cap angle, for a midpoint
    profile.arcTo(R * std::sin(a), R - R * std::cos(a), first.radius, h);
  } else {
    profile.lineTo(first.radius, 0);
  }
}

// A groove in the middle of a long section, when it fits: transitions and end treatments
// each use less than 0.3 of a section's length, the groove stays within [0.34, 0.66].
bool drawGroove(HalfProfile& profile, const Section& s, double bore, SeededRandom& rng) {
  const double width = rng.uniform(0.08, 0.15) * s.length;
  const double centre = s.z0 + rng.uniform(0.42, 0.58) * s.length;
  const bool roundBottom = rng.chance(0.5);
  const double depth = roundBottom ? 0.5 * width : std::min(rng.uniform(0.08, 0.2) * s.radius, 0.45 * width);
  if (!(depth > 0.4 && s.radius - depth > bore + 1.5 && centre - 0.5 * width > profile.z() + 0.5)) return false;
  profile.lineTo(s.radius, centre - 0.5 * width);
  if (roundBottom) {  // round-bottomed (torus) groove
    const double half = 0.5 * width;
    profile.arcTo(s.radius - half, centre, s.radius, centre + half);
  } else {
    profile.lineTo(s.radius - depth, centre - 0.5 * width);
    profile.lineTo(s.radius - depth, centre + 0.5 * width);
    profile.lineTo(s.radius, centre + 0.5 * width);
  }
  return true;
}

// From section s to the next one n at s's end: a taper, or a step up or down with an
// optional round root and chamfered edge.
void drawTransition(HalfProfile& profile, const Section& s, const Section& n, SeededRandom& rng) {
  const double end = s.z0 + s.length;
  const double room = 0.3 * std::min({s.length, n.length, std::abs(n.radius - s.radius)});
  const double t = rng.unit();
  if (t < 0.2) {  // taper: a cone from this radius to the next
    const double taper = rng.uniform(0.12, 0.28) * n.length;
    profile.lineTo(s.radius, end);
    profile.lineTo(n.radius, end + taper);
    return;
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

// The sections' sides with at most one groove and the transitions; returns the grooved
// section (-1: none).
int drawSections(HalfProfile& profile, const std::vector<Section>& sections, double bore, SeededRandom& rng) {
  int grooveSection = -1;
  for (size_t i = 0; i < sections.size(); ++i) {
    const Section& s = sections[i];
    if (grooveSection < 0 && s.length > 14 && rng.chance(0.3) && drawGroove(profile, s, bore, rng))
      grooveSection = int(i);
    if (i + 1 == sections.size()) break;
    drawTransition(profile, s, sections[i + 1], rng);
  }
  return grooveSection;
}

// The top end at z = total, drawn inwards to the axis (or bore).
void drawTopEnd(HalfProfile& profile, const Section& last, const ShaftEnd& end, double bore, double total,
                SeededRandom& rng) {
  const double topRoom = 0.3 * std::min(last.length, last.radius - bore);
  const double c1 = rng.uniform(0.3, 1.0) * topRoom;
  if (end.style == EndStyle::Chamfer) {
    profile.lineTo(last.radius, total - c1);
    profile.lineTo(last.radius - c1, total);
  } else if (end.style == EndStyle::Round) {
    profile.lineTo(last.radius, total - c1);
    profile.arcTo(last.radius - c1 + c1 * kInvSqrt2, total - c1 + c1 * kInvSqrt2, last.radius - c1, total);
  } else if (end.style == EndStyle::Dome) {
    const double R = end.dome_ratio * last.radius;
    const double h = capHeight(last.radius, end.dome_ratio);
    const double a = 0.5 * std::asin(last.radius / R);
    profile.lineTo(last.radius, total - h);
    profile.arcTo(R * std::sin(a), total - R + R * std::cos(a), 0, total);
  } else {
    profile.lineTo(last.radius, total);
  }
  if (end.style == EndStyle::CentreDrill) {
    const double drill = rng.uniform(0.12, 0.25) * last.radius;
    const double depth = rng.uniform(0.3, 0.6) * std::min(last.length, 2 * last.radius);
    profile.lineTo(drill, total);
    profile.lineTo(drill, total - depth);
    profile.lineTo(0, total - depth - drill / kDrillPointTan);
  } else if (end.style != EndStyle::Dome) {
    profile.lineTo(bore, total);
  }
}

// Keyways, cross holes and wrench flats on sections that kept their plain cylinder.
void cutFeatures(SolidBuilder& part, const std::vector<Section>& sections, int grooveSection, double bore,
                 SeededRandom& rng) {
  for (size_t i = 0; i < sections.size(); ++i) {
    const Section& s = sections[i];
    if (int(i) == grooveSection || s.length < 12) continue;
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
}

}  // namespace

BuiltPart buildShaft(SeededRandom& rng) {
  const std::vector<Section> sections = randomSections(rng);
  const double total = sections.back().z0 + sections.back().length;
  double smallest = sections[0].radius;
  for (const Section& s : sections) smallest = std::min(smallest, s.radius);
  const bool hollow = rng.chance(0.15);
  const double bore = hollow ? rng.uniform(0.3, 0.7) * smallest : 0.0;
  ShaftEnd bottom, top;
  bottom.dome_ratio = rng.uniform(1.05, 2.0);
  top.dome_ratio = rng.uniform(1.05, 2.0);
  bottom.style = randomEndStyle(sections.front(), bottom.dome_ratio, hollow, rng);
  top.style = randomEndStyle(sections.back(), top.dome_ratio, hollow, rng);

  HalfProfile profile;
  drawBottomEnd(profile, sections.front(), bottom, bore, rng);
  const int grooveSection = drawSections(profile, sections, bore, rng);
  drawTopEnd(profile, sections.back(), top, bore, total, rng);
  SolidBuilder part(profile.revolve());
  cutFeatures(part, sections, grooveSection, bore, rng);
  return part.result();
}

}  // namespace nvd::synth
