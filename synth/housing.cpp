// Housings. Box housings: an open-top shell (outer block minus a cavity) with rounded
// vertical corners, an optional mounting flange at the foot, screw bosses in the cavity
// corners, holes through the side walls (some with an outside boss), and a finished top rim.
// Round housings (bearing housings, cups): a cylinder with a blind bore and bearing-seat
// step, a round or square foot flange with bolt holes, finished rims, a floor fillet, a shaft
// hole, tapped holes in the rim and a radial lubrication hole.
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <cmath>
#include <algorithm>
#include <gp_Ax2.hxx>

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
const gp_Ax1 kAxis(gp_Pnt(0, 0, 0), kZ);

std::function<bool(const gp_Pnt&)> onCircle(double z, double radius) {
  return [z, radius](const gp_Pnt& p) {
    return std::abs(p.Z() - z) < 1e-4 && std::abs(std::hypot(p.X(), p.Y()) - radius) < 1e-3;
  };
}

BuiltPart buildRoundHousing(SeededRandom& rng) {
  const double radius = rng.uniform(20, 70);
  const double height = rng.uniform(0.4, 1.2) * radius;
  const double wall = std::min(rng.uniform(3.0, 9.0), 0.3 * radius);
  const double floor = std::min(rng.uniform(3.0, 10.0), 0.4 * height);
  const double bore = radius - wall;
  SolidBuilder part(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), kZ), radius, height).Shape());

  // Foot flange: round with a bolt circle, or square with corner holes.
  const double flangeDraw = rng.unit();
  double flangeThickness = 0;
  if (flangeDraw < 0.65) {
    const double overhang = rng.uniform(0.25, 0.6) * radius + 6.0;
    flangeThickness = std::min(rng.uniform(0.15, 0.35) * height, 0.5 * height);
    const double holeRadius = std::clamp(0.15 * overhang, 1.5, 8.0);
    std::vector<gp_Pnt> mouths;
    bool flangeKept = false;
    if (flangeDraw < 0.35) {
      flangeKept = part.fuse(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), kZ), radius + overhang, flangeThickness).Shape());
      const int bolts = rng.integer(3, 6);
      const double circle = radius + 0.5 * overhang;
      for (int i = 0; i < bolts; ++i) {
        const double a = 2 * M_PI * i / bolts;
        mouths.push_back({circle * std::cos(a), circle * std::sin(a), flangeThickness});
      }
    } else {
      const double half = radius + overhang;
      const double corner = rng.chance(0.6) ? rng.uniform(0.2, 0.5) * overhang : 0.0;
      flangeKept = part.fuse(extrude(roundedRectangle(gp_Ax2(gp_Pnt(0, 0, 0), kZ, kX), 2 * half, 2 * half, corner),
                                     flangeThickness * gp_Vec(kZ)));
      const double c = half - 0.5 * overhang;
      mouths = {{-c, -c, flangeThickness}, {c, -c, flangeThickness}, {c, c, flangeThickness},
                {-c, c, flangeThickness}};
    }
    if (flangeKept) {
      // Round the concave foot of the cylinder on the flange (a torus).
      finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, onCircle(flangeThickness, radius)),
                  std::min(0.4 * (height - flangeThickness), 0.3 * overhang), 0.5, 0.0);
      drillHoles(part, mouths, kZ.Reversed(), randomHole(rng, holeRadius, flangeThickness, 0.3 * overhang, false));
    } else {
      flangeThickness = 0;
    }
  }
  finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, onCircle(height, radius)), 0.4 * wall, 0.3, 0.4);

  // Blind bore, often with a wider bearing seat at the mouth.
  if (!part.cut(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, floor), kZ), bore, height - floor + 1.0).Shape()))
    throw GenerationFailed("round housing bore failed");
  finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, onCircle(floor, bore)),
              std::min(0.3 * bore, 0.3 * (height - floor)), 0.45, 0.0);
  double innerRim = bore;
  if (rng.chance(0.45) && wall > 4.0) {
    const double seat = bore + rng.uniform(0.25, 0.5) * wall;
    const double seatDepth = rng.uniform(0.15, 0.4) * (height - floor);
    if (part.cut(
            BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, height - seatDepth), kZ), seat, seatDepth + 1.0).Shape()))
      innerRim = seat;
  }
  finishEdges(part, rng, circularEdgesAround(part.shape(), kAxis, onCircle(height, innerRim)),
              0.3 * (radius - innerRim), 0.15, 0.45);

  // Shaft hole through the floor.
  if (rng.chance(0.6)) {
    HoleSpec hole;
    hole.radius = rng.uniform(0.2, 0.5) * bore;
    hole.depth = floor;
    drillHoles(part, {gp_Pnt(0, 0, floor)}, kZ.Reversed(), hole);
  }
  // Tapped holes in the rim for a cover.
  const double rimWidth = radius - innerRim;
  if (rimWidth > 5.0 && rng.chance(0.5)) {
    const int count = rng.integer(3, 6);
    const double circle = 0.5 * (radius + innerRim);
    HoleSpec hole;
    hole.kind = HoleKind::Blind;
    hole.radius = rng.uniform(0.15, 0.25) * rimWidth;
    hole.depth = std::min(rng.uniform(1.0, 2.0) * rimWidth, 0.4 * height);
    hole.drillPoint = rng.chance(0.6);
    std::vector<gp_Pnt> mouths;
    const double phase = rng.uniform(0.0, M_PI / count);
    for (int i = 0; i < count; ++i) {
      const double a = phase + 2 * M_PI * i / count;
      mouths.push_back({circle * std::cos(a), circle * std::sin(a), height});
    }
    drillHoles(part, mouths, kZ.Reversed(), hole);
  }
  // Radial lubrication hole through the wall, above the flange.
  const double lubeZ = flangeThickness + 0.5 * (height - flangeThickness);
  const double lubeRadius = std::min(rng.uniform(1.0, 3.0), 0.2 * (height - flangeThickness));
  if (rng.chance(0.4) && lubeZ > floor + lubeRadius + 1.0) {
    HoleSpec hole = randomHole(rng, lubeRadius, wall, 1.8 * lubeRadius, false);
    drillHoles(part, {gp_Pnt(radius, 0, lubeZ)}, kX.Reversed(), hole);
  }
  return part.result();
}

BuiltPart buildBoxHousing(SeededRandom& rng) {
  const double length = rng.uniform(50, 150);
  const double width = length * rng.uniform(0.5, 1.0);
  const double height = std::max(20.0, width * rng.uniform(0.3, 0.8));
  const double wall = rng.uniform(2.5, 7.0);
  const double floor = rng.uniform(3.0, 9.0);

  // Outer block as a rounded-rectangle prism: its vertical corners are already cylinders.
  const double outerRadius = rng.chance(0.6) ? rng.uniform(wall, 0.2 * width) : 0.0;
  const gp_Ax2 base(gp_Pnt(0, 0, 0), kZ, kX);
  SolidBuilder part(extrude(roundedRectangle(base, length, width, outerRadius), height * gp_Vec(kZ)));

  // Mounting flange along the foot, wider than the block in X, with two holes per side.
  const bool flange = rng.chance(0.4);
  double flangeThickness = 0;
  if (flange) {
    const double overhang = rng.uniform(10, 22);
    flangeThickness = std::min(rng.uniform(3.0, 8.0), 0.5 * height);
    const double flangeWidth = std::min(width, rng.uniform(0.6, 1.0) * width);
    const double corner = rng.chance(0.6) ? rng.uniform(0.2, 0.45) * overhang : 0.0;
    part.fuse(extrude(roundedRectangle(base, length + 2 * overhang, flangeWidth, corner),
                      flangeThickness * gp_Vec(kZ)));
    const double radius = std::min(rng.uniform(0.15, 0.25) * overhang, 0.12 * flangeWidth);
    HoleSpec hole = randomHole(rng, radius, flangeThickness, 0.35 * overhang, false);
    const double x = 0.5 * length + 0.5 * overhang, y = 0.3 * flangeWidth;
    drillHoles(part, {{-x, -y, flangeThickness}, {-x, y, flangeThickness}, {x, -y, flangeThickness},
                      {x, y, flangeThickness}},
               kZ.Reversed(), hole);
  }

  // Cavity from the top; its corner radius keeps the wall even when the outside is round.
  const double innerLength = length - 2 * wall, innerWidth = width - 2 * wall;
  const double innerRadius = outerRadius > wall ? outerRadius - wall
                             : rng.chance(0.5)  ? rng.uniform(0.05, 0.15) * innerWidth
                                                : 0.0;
  const double depth = height - floor;
  if (!part.cut(makePocketTool(gp_Ax2(gp_Pnt(0, 0, height), kZ, kX), innerLength, innerWidth, depth,
                               innerRadius)))
    throw GenerationFailed("housing cavity failed");
  if (rng.chance(0.3)) {  // round the cavity floor edges
    auto floorEdges = selectEdges(part.shape(), [&](const EdgeInfo& e) {
      return std::abs(e.midpoint.Z() - floor) < 1e-4 && std::abs(e.midpoint.X()) < 0.5 * innerLength + 1e-4 &&
             std::abs(e.midpoint.Y()) < 0.5 * innerWidth + 1e-4;
    });
    part.round(floorEdges, rng.uniform(0.2, 0.6) * std::min(wall, 0.3 * depth));
  }

  // Screw bosses in the cavity corners, merged into the walls.
  if (rng.chance(0.5)) {
    const double radius = std::min(rng.uniform(1.2, 2.0) * wall, 0.15 * innerWidth);
    const double x = 0.5 * innerLength - 0.6 * radius, y = 0.5 * innerWidth - 0.6 * radius;
    const double bossHeight = depth - rng.uniform(0.0, 0.3) * depth;
    std::vector<TopoDS_Shape> bosses;
    const double holeRadius = rng.uniform(0.3, 0.5) * radius;
    const double holeDepth = rng.uniform(0.4, 0.8) * bossHeight;
    std::vector<gp_Pnt> mouths;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        bosses.push_back(makeBossTool(gp_Ax2(gp_Pnt(sx * x, sy * y, floor), kZ, kX), radius, bossHeight));
        mouths.push_back(gp_Pnt(sx * x, sy * y, floor + bossHeight));
      }
    bool kept = true;
    for (const TopoDS_Shape& boss : bosses) kept = part.fuse(boss) && kept;
    if (kept) {
      HoleSpec hole;
      hole.kind = HoleKind::Blind;
      hole.radius = holeRadius;
      hole.depth = holeDepth;
      hole.drillPoint = rng.chance(0.5);
      drillHoles(part, mouths, kZ.Reversed(), hole);
    }
  }

  // Holes through the +X side wall (cable glands, shaft seats), sometimes with an outer boss.
  if (rng.chance(0.65)) {
    const int holes = rng.integer(1, 2);
    const double radius = std::min(rng.uniform(0.08, 0.2) * std::min(depth, innerWidth), 0.2 * innerWidth);
    const double z = floor + 0.5 * depth;
    const bool outerBoss = rng.chance(0.35) && z + 1.6 * radius < height && z - 1.6 * radius > flangeThickness;
    for (int i = 0; i < holes; ++i) {
      const double y = holes == 1 ? 0.0 : (i == 0 ? -0.25 : 0.25) * innerWidth;
      const gp_Pnt mouth(0.5 * length, y, z);
      if (outerBoss) {
        const double bossHeight = rng.uniform(0.4, 1.0) * radius;
        part.fuse(makeBossTool(gp_Ax2(mouth, kX, kZ), 1.6 * radius, bossHeight, 1.0));
        HoleSpec hole;
        hole.radius = radius;
        hole.depth = wall + bossHeight + 1.0;
        drillHoles(part, {mouth.Translated(bossHeight * gp_Vec(kX))}, kX.Reversed(), hole);
      } else {
        HoleSpec hole = randomHole(rng, radius, wall, 1.4 * radius, false);
        drillHoles(part, {mouth}, kX.Reversed(), hole);
      }
    }
  }

  // Top rim: the outer boundary of the top face (lines and arcs) rounded or chamfered.
  const gp_Pnt onRim(0.5 * length - 0.5 * wall, 0, height);
  finishEdges(part, rng, outerBoundaryOfPlanarFace(part.shape(), kZ, onRim), 0.4 * wall, 0.25, 0.3);
  // A drain or cable hole in the floor.
  if (rng.chance(0.3)) {
    HoleSpec hole = randomHole(rng, rng.uniform(0.05, 0.12) * innerWidth, floor, 0.2 * innerWidth, false);
    drillHoles(part, {gp_Pnt(0, 0, floor)}, kZ.Reversed(), hole);
  }
  return part.result();
}

}  // namespace

BuiltPart buildHousing(SeededRandom& rng) {
  return rng.chance(0.35) ? buildRoundHousing(rng) : buildBoxHousing(rng);
}

}  // namespace nvd::synth
