// Brackets: an L-section angle (base leg on the XY plane, upright leg at x = 0, both
// extruded along Y) with rounded bends, gusset ribs, rounded free corners, and holes or
// slots through both legs.
#include <algorithm>
#include <gp_Ax2.hxx>
#include <gp_Pnt2d.hxx>

#include "synth/bosses.h"
#include "synth/cut_tools.h"
#include "synth/edge_selection.h"
#include "synth/families.h"
#include "synth/fillets.h"
#include "synth/holes.h"
#include "synth/profiles.h"
#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {
const gp_Dir kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

bool near(double a, double b) { return std::abs(a - b) < 1e-4; }
}  // namespace

BuiltPart buildBracket(SeededRandom& rng) {
  const double baseLength = rng.uniform(35, 120);   // along X
  const double height = rng.uniform(30, 110);       // along Z
  const double width = rng.uniform(20, 100);        // along Y
  const double baseThickness = rng.uniform(3, 12);
  const double uprightThickness = baseThickness * rng.uniform(0.8, 1.3);
  const double tb = baseThickness, tu = uprightThickness;

  // L profile in the XZ plane (frame X = world X, frame Y = world Z), extruded along +Y.
  const gp_Ax2 profileFrame(gp_Pnt(0, 0, 0), gp_Dir(0, -1, 0), kX);
  const TopoDS_Face profile = polygon(profileFrame, {{0, 0}, {baseLength, 0}, {baseLength, tb},
                                                     {tu, tb}, {tu, height}, {0, height}});
  SolidBuilder part(extrude(profile, width * gp_Vec(kY)));

  // Bends: inner (concave) and outer corner, both straight edges along Y, rounded together
  // so a constant wall thickness is possible (outer radius = inner + thickness).
  const double innerRadius = rng.uniform(0.3, 1.5) * std::min(tb, tu);
  const double bend = rng.unit();
  if (bend < 0.7) {
    auto inner = straightEdgesAlong(part.shape(), kY, [&](const gp_Pnt& p) {
      return near(p.X(), tu) && near(p.Z(), tb);
    });
    part.round(inner, innerRadius);
    if (bend < 0.45) {
      auto outer = straightEdgesAlong(part.shape(), kY, [&](const gp_Pnt& p) {
        return near(p.X(), 0) && near(p.Z(), 0);
      });
      part.round(outer, innerRadius + std::min(tb, tu));
    }
  }
  // Top of the upright and end of the base: small rounds or chamfers along Y.
  finishEdges(part, rng, straightEdgesAlong(part.shape(), kY, [&](const gp_Pnt& p) {
                return near(p.Z(), height);
              }), 0.45 * tu, 0.3, 0.2);
  // Free corners of the base (vertical edges at its far end) and upright (edges along X at top).
  const double baseFree = baseLength - tu;
  finishEdges(part, rng, straightEdgesAlong(part.shape(), kZ, [&](const gp_Pnt& p) {
                return near(p.X(), baseLength);
              }), std::min(0.35 * width, 0.4 * baseFree), 0.5, 0.2);

  // Holes through the base (vertical) and the upright (horizontal), in one or two columns.
  const int columns = width > 45 && rng.chance(0.6) ? 2 : 1;
  const double holeRadius = std::clamp(rng.uniform(0.06, 0.12) * width / columns, 1.5, 9.0);
  std::vector<double> ys;
  for (int c = 0; c < columns; ++c) ys.push_back(width * (columns == 1 ? 0.5 : (c == 0 ? 0.27 : 0.73)));

  // Ribs go between hole columns (or at both sides when there is one column).
  const int ribs = rng.chance(0.55) ? (columns == 2 ? 1 : 2) : 0;
  const double ribThickness = std::min(rng.uniform(0.6, 1.2) * std::min(tb, tu), 0.12 * width);
  if (ribs > 0) {
    const double legA = rng.uniform(0.35, 0.75) * baseFree;
    const double legB = rng.uniform(0.35, 0.75) * (height - tb);
    for (int i = 0; i < ribs; ++i) {
      const double y = ribs == 1 ? 0.5 * width
                                 : (i == 0 ? 0.5 * ribThickness + 0.5 : width - 0.5 * ribThickness - 0.5);
      part.fuse(makeRibTool(gp_Pnt(tu, y, tb), kX, legA, kZ, legB, kY, ribThickness));
    }
  }

  const double clearOfBend = tu + innerRadius + holeRadius * 2.2;
  if (baseLength - clearOfBend > holeRadius * 2.5 && rng.chance(0.85)) {
    HoleSpec hole = randomHole(rng, holeRadius, tb, 1.8 * holeRadius, false);
    const double mouth = std::max(hole.radius, hole.counterRadius);
    const double x = std::max(clearOfBend, baseLength - std::max(2.2 * mouth, 0.35 * baseFree));
    std::vector<gp_Pnt> mouths;
    for (double y : ys) mouths.push_back({x, y, tb});
    if (rng.chance(0.4) && baseLength - clearOfBend > 8 * mouth) {  // a slot instead of a hole
      std::vector<TopoDS_Shape> slots;
      const double slotLength = std::min(rng.uniform(3, 6) * holeRadius, baseLength - clearOfBend - mouth);
      for (double y : ys)
        slots.push_back(makeSlotTool(gp_Ax2(gp_Pnt(baseLength - mouth - 0.5 * slotLength - 1.0, y, tb), kZ, kX),
                                     slotLength, 2 * holeRadius, tb + 1.0));
      part.cut(slots);
    } else {
      drillHoles(part, mouths, kZ.Reversed(), hole);
    }
  }
  const double uprightClear = tb + innerRadius + holeRadius * 2.2;
  if (height - uprightClear > holeRadius * 3 && rng.chance(0.8)) {
    HoleSpec hole = randomHole(rng, holeRadius, tu, 1.8 * holeRadius, false);
    const double mouth = std::max(hole.radius, hole.counterRadius);
    const double z = std::max(uprightClear, height - std::max(2.2 * mouth, 0.3 * (height - tb)));
    std::vector<gp_Pnt> mouths;
    for (double y : ys) mouths.push_back({0, y, z});
    if (rng.chance(0.3) && height - uprightClear > 8 * mouth) {
      std::vector<TopoDS_Shape> slots;
      const double slotLength = std::min(rng.uniform(3, 6) * holeRadius, height - uprightClear - mouth);
      for (double y : ys)
        slots.push_back(makeSlotTool(gp_Ax2(gp_Pnt(0, y, height - mouth - 0.5 * slotLength - 1.0), kX.Reversed(), kZ),
                                     slotLength, 2 * holeRadius, tu + 1.0));
      part.cut(slots);
    } else {
      drillHoles(part, mouths, kX, hole);
    }
  }
  return part.result();
}

}  // namespace nvd::synth
