// Flanges: a disc with a coaxial hub and a bore, a bolt circle, and the usual finishing:
// rounded hub root (torus), chamfered rims (cones), an optional raised face, D-flats on the
// disc and a keyway in the bore.
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Ax2.hxx>

#include "synth/cut_tools.h"
#include "synth/edge_selection.h"
#include "synth/families.h"
#include "synth/fillets.h"
#include "synth/holes.h"
#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {
const gp_Dir kZ(0, 0, 1);
const gp_Ax1 kAxis(gp_Pnt(0, 0, 0), kZ);

std::function<bool(const gp_Pnt&)> atHeight(double z) {
  return [z](const gp_Pnt& p) { return std::abs(p.Z() - z) < 1e-4; };
}
std::function<bool(const gp_Pnt&)> atHeightAndRadius(double z, double radius) {
  return [z, radius](const gp_Pnt& p) {
    return std::abs(p.Z() - z) < 1e-4 && std::abs(std::hypot(p.X(), p.Y()) - radius) < 1e-3;
  };
}
}  // namespace

BuiltPart buildFlange(SeededRandom& rng) {
  const double radius = rng.uniform(25, 100);
  const double thickness = rng.uniform(0.08, 0.25) * radius;
  const bool hasHub = rng.chance(0.75);
  const double hubRadius = rng.uniform(0.3, 0.55) * radius;
  const double hubHeight = hasHub ? rng.uniform(0.15, 0.7) * radius : 0.0;
  const double boreRadius = rng.uniform(0.35, 0.75) * (hasHub ? hubRadius : 0.5 * radius);
  const double top = thickness + hubHeight;

  SolidBuilder part(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), kZ), radius, thickness).Shape());
  if (hasHub) {
    const double embed = 0.3 * thickness;
    if (!part.fuse(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, thickness - embed), kZ), hubRadius,
                                            hubHeight + embed)
                       .Shape()))
      throw GenerationFailed("hub did not fuse");
    finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, atHeightAndRadius(thickness, hubRadius)),
                std::min({0.5 * hubHeight, 0.4 * (radius - hubRadius), 0.5 * thickness}), 0.65, 0.1);
    finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, atHeight(top)),
                std::min(0.3 * hubHeight, 0.4 * (hubRadius - boreRadius)), 0.3, 0.4);
  }
  finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, atHeightAndRadius(thickness, radius)),
              0.4 * thickness, 0.35, 0.4);
  finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, atHeightAndRadius(0, radius)),
              0.3 * thickness, 0.15, 0.3);

  // Raised face: a thin ring proud of the bottom face, sealing surface for a gasket.
  double raisedRadius = 0;
  if (rng.chance(0.3)) {
    raisedRadius = rng.uniform(1.15, 1.5) * std::max(boreRadius, hasHub ? hubRadius : boreRadius);
    const double rise = rng.uniform(1.0, 3.0);
    const bool kept =
        raisedRadius < 0.8 * radius &&
        part.fuse(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -rise), kZ), raisedRadius, rise + 0.3).Shape());
    if (!kept) raisedRadius = 0;
  }

  const double bottom = -5.0;
  part.cut(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, bottom), kZ), boreRadius, top - bottom + 5.0).Shape());
  finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, atHeightAndRadius(top, boreRadius)),
              std::min(0.25 * boreRadius, 0.3 * top), 0.2, 0.45);

  // Bolt circle between the hub (or raised face) and the rim.
  const double inner = std::max(hasHub ? hubRadius : boreRadius, raisedRadius);
  const double room = radius - inner;
  const int bolts = rng.integer(3, 8);
  const double boltCircle = inner + rng.uniform(0.4, 0.6) * room;
  const double spacing = 2 * M_PI * boltCircle / bolts;
  const double boltRadius = std::min({rng.uniform(0.1, 0.22) * room, 0.28 * spacing, 12.0});
  if (boltRadius > 1.2) {
    HoleSpec hole = randomHole(rng, boltRadius, thickness, std::min(0.4 * room, 0.45 * spacing), false);
    const double phase = rng.chance(0.5) ? 0.0 : M_PI / bolts;
    std::vector<gp_Pnt> mouths;
    for (int i = 0; i < bolts; ++i) {
      const double a = phase + 2 * M_PI * i / bolts;
      mouths.push_back({boltCircle * std::cos(a), boltCircle * std::sin(a), thickness});
    }
    drillHoles(part, mouths, kZ.Reversed(), hole);
  }

  // D-flats: one or two planar cuts across the rim.
  if (rng.chance(0.2)) {
    const double depth = rng.uniform(0.05, 0.15) * radius;
    const int flats = rng.integer(1, 2);
    for (int i = 0; i < flats; ++i) {
      const double s = i == 0 ? 1.0 : -1.0;
      const gp_Ax2 frame(gp_Pnt(s * radius, 0, 0.5 * thickness), gp_Dir(s, 0, 0), kZ);
      part.cut(makeSlabTool(frame, 4 * radius, 4 * radius, depth));
    }
  }
  // Keyway along the bore.
  if (rng.chance(0.25)) {
    const double keyWidth = rng.uniform(0.25, 0.4) * boreRadius;
    const double keyDepth = rng.uniform(0.15, 0.3) * boreRadius;
    part.cut(BRepPrimAPI_MakeBox(gp_Pnt(boreRadius - 1.0, -0.5 * keyWidth, bottom), keyDepth + 1.0, keyWidth,
                                 top - bottom + 5.0)
                 .Shape());
  }
  return part.result();
}

}  // namespace nvd::synth
