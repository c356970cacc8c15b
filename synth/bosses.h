#pragma once
// Material-adding tools: bosses and ribs. Like the cutting tools they reach a little into
// the part (`embed`) so the fuse meets volume, not a coincident face.
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>

namespace nvd::synth {

// Cylinder standing on the surface at the frame origin along the frame's Z axis.
TopoDS_Shape makeBossTool(const gp_Ax2& surfaceFrame, double radius, double height, double embed = 0.5);

// Triangular rib (gusset) in the corner between two faces: `corner` is the inner corner
// line's point, legA/legB run along the two faces, the rib is `thickness` thick across
// `across` (centred on `corner`).
TopoDS_Shape makeRibTool(const gp_Pnt& corner, const gp_Dir& legA, double lengthA,
                         const gp_Dir& legB, double lengthB, const gp_Dir& across,
                         double thickness, double embed = 0.3);

}  // namespace nvd::synth

namespace nvd::synth {
class SeededRandom;
class SolidBuilder;
// A boss with what usually comes with it: maybe a round at its foot (torus), a chamfer or
// round on its top rim (cone/torus), and a hole down its axis through the boss and
// `materialBelow` more (blind when materialBelow is 0). Returns whether the boss was kept.
bool addBoss(SolidBuilder& part, SeededRandom& rng, const gp_Ax2& surfaceFrame, double radius,
             double height, double materialBelow);
}  // namespace nvd::synth
