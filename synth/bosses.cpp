#include "synth/bosses.h"

#include <BRepPrimAPI_MakeCylinder.hxx>

#include "synth/profiles.h"

namespace nvd::synth {

TopoDS_Shape makeBossTool(const gp_Ax2& surfaceFrame, double radius, double height, double embed) {
  gp_Ax2 base = surfaceFrame;
  base.Translate(-embed * gp_Vec(surfaceFrame.Direction()));
  return BRepPrimAPI_MakeCylinder(base, radius, height + embed).Shape();
}

TopoDS_Shape makeRibTool(const gp_Pnt& corner, const gp_Dir& legA, double lengthA,
                         const gp_Dir& legB, double lengthB, const gp_Dir& across,
                         double thickness, double embed) {
  // Profile plane spanned by legA (X) and legB; start half a thickness back along `across`.
  const gp_Pnt start = corner.Translated(-0.5 * thickness * gp_Vec(across))
                           .Translated(-embed * gp_Vec(legA))
                           .Translated(-embed * gp_Vec(legB));
  const gp_Ax2 frame(start, across, legA);
  // In this frame X = legA and Y = across x legA, which is +/- legB; pick the sign.
  const double ySign = gp_Vec(frame.YDirection()).Dot(gp_Vec(legB)) > 0 ? 1.0 : -1.0;
  const TopoDS_Face triangle = polygon(
      frame, {{0, 0}, {lengthA + embed, 0}, {0, ySign * (lengthB + embed)}});
  return extrude(triangle, thickness * gp_Vec(across));
}

}  // namespace nvd::synth

#include <algorithm>

#include "synth/edge_selection.h"
#include "synth/fillets.h"
#include "synth/holes.h"
#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {

bool addBoss(SolidBuilder& part, SeededRandom& rng, const gp_Ax2& surfaceFrame, double radius,
             double height, double materialBelow) {
  if (!part.fuse(makeBossTool(surfaceFrame, radius, height))) return false;
  const gp_Ax1 axis = surfaceFrame.Axis();
  const gp_Pnt foot = surfaceFrame.Location();
  const gp_Pnt top = foot.Translated(height * gp_Vec(surfaceFrame.Direction()));
  auto atHeight = [&](const gp_Pnt& ref) {
    return [ref, axis](const gp_Pnt& p) {
      return std::abs(gp_Vec(ref, p).Dot(gp_Vec(axis.Direction()))) < 1e-4;
    };
  };
  const double holeRadius = rng.uniform(0.3, 0.55) * radius;
  const bool drilled = rng.chance(0.7);
  finishEdges(part, rng, circularEdgesAround(part.shape(), axis, atHeight(foot)),
              std::min(0.4 * height, 0.5 * radius), 0.45, 0.0);
  finishEdges(part, rng, circularEdgesAround(part.shape(), axis, atHeight(top)),
              std::min(0.4 * height, 0.6 * (radius - (drilled ? holeRadius : 0.0))), 0.25, 0.35);
  if (drilled) {
    HoleSpec hole;
    hole.radius = holeRadius;
    if (materialBelow > 0 && rng.chance(0.6)) {
      hole.kind = HoleKind::Through;
      hole.depth = height + materialBelow;
    } else {
      hole.kind = HoleKind::Blind;
      hole.depth = rng.uniform(0.5, 0.9) * height;
      hole.drillPoint = rng.chance(0.6);
    }
    drillHoles(part, {top}, surfaceFrame.Direction().Reversed(), hole);
  }
  return true;
}

}  // namespace nvd::synth
