// Plates: a rectangular slab with rounded or chamfered corners, a finished top rim, a bolt
// pattern near the corners, and one or two central features (pocket, window, slots, large
// bore, bosses, spherical seats).
#include <BRepPrimAPI_MakeBox.hxx>
#include <algorithm>
#include <gp_Ax2.hxx>

#include "synth/bosses.h"
#include "synth/cut_tools.h"
#include "synth/edge_selection.h"
#include "synth/families.h"
#include "synth/fillets.h"
#include "synth/holes.h"
#include "synth/random.h"
#include "synth/solid_builder.h"

namespace nvd::synth {
namespace {

const gp_Dir kUp(0, 0, 1);
const gp_Dir kDown(0, 0, -1);

// Free rectangle of the top face (centre cx, cy; half sizes hx, hy) for one central feature.
struct Region {
  double cx, cy, hx, hy;
};

gp_Ax2 topFrame(double x, double y, double z) { return gp_Ax2(gp_Pnt(x, y, z), kUp, gp_Dir(1, 0, 0)); }

void addCentralFeature(SolidBuilder& part, SeededRandom& rng, const Region& r, double thickness) {
  const double top = thickness;
  const double small = std::min(r.hx, r.hy);
  const double u = rng.unit();
  if (u < 0.23) {  // pocket, sometimes a through window
    const double length = rng.uniform(0.8, 1.6) * r.hx;
    const double width = rng.uniform(0.8, 1.6) * r.hy;
    const bool window = rng.chance(0.2);
    const double depth = window ? thickness : rng.uniform(0.3, 0.7) * thickness;
    const double corner = rng.chance(0.65) ? rng.uniform(0.1, 0.45) * std::min(length, width) : 0.0;
    TopoDS_Shape tool = makePocketTool(topFrame(r.cx, r.cy, top), length, width,
                                       window ? depth + 1.0 : depth, corner);
    if (part.cut(tool) && !window) {
      // Floor fillet: the pocket's floor edges are plane/plane lines and plane/cylinder arcs.
      const double floorZ = top - depth;
      if (rng.chance(0.25)) {
        auto floorEdges = selectEdges(part.shape(), [&](const EdgeInfo& e) {
          return std::abs(e.midpoint.Z() - floorZ) < 1e-4 &&
                 std::abs(e.midpoint.X() - r.cx) < 0.5 * length + 1e-4 &&
                 std::abs(e.midpoint.Y() - r.cy) < 0.5 * width + 1e-4;
        });
        part.round(floorEdges, rng.uniform(0.15, 0.4) * depth);
      }
    }
  } else if (u < 0.42) {  // parallel slots
    const int count = rng.integer(1, 3);
    const double width = std::min(rng.uniform(0.12, 0.3) * r.hy * 2.0 / count, 0.45 * r.hy);
    const double length = rng.uniform(1.0, 1.8) * r.hx;
    const bool through = rng.chance(0.6);
    const double depth = through ? thickness + 1.0 : rng.uniform(0.3, 0.7) * thickness;
    std::vector<TopoDS_Shape> tools;
    for (int i = 0; i < count; ++i) {
      const double y = r.cy + r.hy * (count == 1 ? 0.0 : -0.6 + 1.2 * i / (count - 1));
      tools.push_back(makeSlotTool(topFrame(r.cx, y, top), length, width, depth));
    }
    part.cut(tools);
  } else if (u < 0.57) {  // large bore
    const double radius = rng.uniform(0.35, 0.75) * small;
    HoleSpec hole = randomHole(rng, radius, thickness, 0.95 * small);
    drillHoles(part, {gp_Pnt(r.cx, r.cy, top)}, kDown, hole);
    if (hole.kind == HoleKind::Through)
      finishEdges(part, rng, circularEdgesAround(part.shape(), gp_Ax1(gp_Pnt(r.cx, r.cy, 0), kUp)),
                  std::min(0.3 * thickness, 0.3 * radius), 0.3, 0.4);
  } else if (u < 0.8) {  // bosses
    const int count = rng.integer(1, 2);
    const double radius = rng.uniform(0.25, 0.5) * (count == 1 ? small : std::min(r.hy, 0.5 * r.hx));
    const double height = rng.uniform(0.6, 2.0) * thickness;
    for (int i = 0; i < count; ++i) {
      const double x = r.cx + (count == 1 ? 0.0 : (i == 0 ? -0.5 : 0.5) * r.hx);
      addBoss(part, rng, topFrame(x, r.cy, top), radius, height, thickness);
    }
  } else if (u < 0.95) {  // spherical seats
    const int count = rng.integer(1, 3);
    const double mouth = rng.uniform(0.3, 0.7) * std::min(r.hy, r.hx / count);
    const double depth = std::min(rng.uniform(0.2, 0.6) * mouth, 0.6 * thickness);
    std::vector<TopoDS_Shape> tools;
    for (int i = 0; i < count; ++i) {
      const double x = r.cx + r.hx * (count == 1 ? 0.0 : -0.6 + 1.2 * i / (count - 1));
      tools.push_back(makeDimpleTool(topFrame(x, r.cy, top), mouth, depth));
    }
    part.cut(tools);
  }
}

}  // namespace

BuiltPart buildPlate(SeededRandom& rng) {
  const double length = rng.uniform(40, 160);
  const double width = length * rng.uniform(0.4, 1.0);
  const double thickness = std::clamp(rng.uniform(0.05, 0.18) * width, 3.0, 25.0);
  SolidBuilder part(
      BRepPrimAPI_MakeBox(gp_Pnt(-0.5 * length, -0.5 * width, 0), length, width, thickness).Shape());

  // Corners first, then the rim: the vertical edges are parallel, so their rounds never
  // meet at a corner, and the rim then runs along one tangent chain of lines and arcs.
  double cornerSize = 0;
  const double cornerDraw = rng.uniform(0.05, 0.25) * width;
  const EdgeFinish corners = finishEdges(part, rng, straightEdgesAlong(part.shape(), kUp),
                                         cornerDraw, 0.55, 0.2);
  if (corners != EdgeFinish::None) cornerSize = cornerDraw;
  finishEdges(part, rng, outerBoundaryOfPlanarFace(part.shape(), kUp, gp_Pnt(0, 0, thickness)),
              0.45 * thickness, 0.3, 0.25);

  // Bolt pattern near the corners.
  double holeZone = 0;  // how far in from the long edges the bolt holes reach
  if (rng.chance(0.7)) {
    const double radius = std::clamp(rng.uniform(0.03, 0.07) * width, 1.5, 10.0);
    HoleSpec hole = randomHole(rng, radius, thickness, 1.9 * radius);
    const double mouth = std::max(radius, hole.counterRadius);
    const double inset = std::max(2.0 * mouth, 0.6 * cornerSize + mouth + 1.0);
    if (2 * (inset + mouth) < 0.8 * width) {
      const double x = 0.5 * length - inset, y = 0.5 * width - inset;
      std::vector<gp_Pnt> mouths = {{-x, -y, thickness}, {x, -y, thickness}, {x, y, thickness},
                                    {-x, y, thickness}};
      if (length > 2.2 * width && rng.chance(0.5)) {
        mouths.push_back({0, -y, thickness});
        mouths.push_back({0, y, thickness});
      }
      if (drillHoles(part, mouths, kDown, hole)) holeZone = inset + mouth;
    }
  }

  const double margin = std::max(holeZone, 0.12 * width) + 1.0;
  const double hy = 0.5 * width - margin;
  if (hy > 3.0) {
    if (rng.chance(0.35) && length > 1.5 * width) {
      const double hx = 0.25 * length - 0.5 * margin;
      addCentralFeature(part, rng, {-0.25 * length, 0, hx, hy}, thickness);
      addCentralFeature(part, rng, {0.25 * length, 0, hx, hy}, thickness);
    } else {
      addCentralFeature(part, rng, {0, 0, 0.5 * length - margin, hy}, thickness);
    }
  }
  return part.result();
}

}  // namespace nvd::synth
