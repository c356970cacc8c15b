#include "synth/holes.h"

#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Ax2.hxx>

#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {
constexpr double kOvershoot = 0.5;  // mm the tool extends outside the surface
// Twist-drill point angle 118 degrees: the cone's half angle is 59 degrees.
const double kDrillPointTan = std::tan(59.0 * M_PI / 180.0);

TopoDS_Shape cylinderAlong(const gp_Pnt& start, const gp_Dir& dir, double radius, double length) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(start, dir), radius, length).Shape();
}
}  // namespace

TopoDS_Shape makeHoleTool(const gp_Pnt& mouth, const gp_Dir& into, const HoleSpec& hole) {
  const gp_Pnt start = mouth.Translated(-kOvershoot * gp_Vec(into));
  switch (hole.kind) {
    case HoleKind::Through:
      return cylinderAlong(start, into, hole.radius, hole.depth + 2 * kOvershoot);
    case HoleKind::Blind: {
      const double length = hole.depth + kOvershoot;
      TopoDS_Shape bore = cylinderAlong(start, into, hole.radius, length);
      if (!hole.drillPoint) return bore;
      const gp_Pnt bottom = start.Translated(length * gp_Vec(into));
      TopoDS_Shape tip = BRepPrimAPI_MakeCone(gp_Ax2(bottom, into), hole.radius, 0.0,
                                              hole.radius / kDrillPointTan)
                             .Shape();
      return fuseTools(bore, tip);
    }
    case HoleKind::Counterbore: {
      TopoDS_Shape bore = cylinderAlong(start, into, hole.radius, hole.depth + 2 * kOvershoot);
      TopoDS_Shape counter =
          cylinderAlong(start, into, hole.counterRadius, hole.counterDepth + kOvershoot);
      return fuseTools(bore, counter);
    }
    case HoleKind::Countersink: {
      TopoDS_Shape bore = cylinderAlong(start, into, hole.radius, hole.depth + 2 * kOvershoot);
      // 90-degree countersink: the radius shrinks by one per unit of depth, so the cone
      // (started kOvershoot outside) meets the bore at depth counterRadius - radius.
      const double mouthRadius = hole.counterRadius + kOvershoot;
      TopoDS_Shape sink =
          BRepPrimAPI_MakeCone(gp_Ax2(start, into), mouthRadius, 0.0, mouthRadius).Shape();
      return fuseTools(bore, sink);
    }
  }
  return {};
}

HoleSpec randomHole(SeededRandom& rng, double radius, double thickness, double maxMouthRadius,
                    bool allowBlind) {
  HoleSpec hole;
  hole.radius = radius;
  hole.depth = thickness;
  const double room = maxMouthRadius - radius;
  const double u = rng.unit();
  if (u < 0.2 && room > 1.0 && thickness > 4.0) {
    hole.kind = HoleKind::Counterbore;
    hole.counterRadius = radius + rng.uniform(0.5, 1.0) * room;
    hole.counterDepth = rng.uniform(0.2, 0.5) * thickness;
  } else if (u < 0.35 && room > 1.0 && thickness > 3.0) {
    hole.kind = HoleKind::Countersink;
    hole.counterRadius = radius + std::min(rng.uniform(0.5, 1.0) * room, 0.6 * thickness);
  } else if (u < 0.55 && allowBlind && thickness > 4.0) {
    hole.kind = HoleKind::Blind;
    hole.depth = rng.uniform(0.35, 0.7) * thickness;
    // Keep the drill point inside the material.
    hole.drillPoint = hole.depth + radius / kDrillPointTan < 0.9 * thickness && rng.chance(0.7);
  }
  return hole;
}

}  // namespace nvd::synth

namespace nvd::synth {
bool drillHoles(SolidBuilder& part, const std::vector<gp_Pnt>& mouths, const gp_Dir& into,
                const HoleSpec& hole) {
  std::vector<TopoDS_Shape> tools;
  for (const gp_Pnt& mouth : mouths) tools.push_back(makeHoleTool(mouth, into, hole));
  return part.cut(tools);
}
}  // namespace nvd::synth
