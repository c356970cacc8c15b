#pragma once
// Cutting tools for drilled holes. A hole starts at `mouth` on the part's surface and goes
// along `into` (pointing into the material); every tool starts a little outside the
// surface so the cut never leaves a sliver face coincident with it.
#include <TopoDS_Shape.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <vector>

namespace nvd::synth {

class SeededRandom;

enum class HoleKind { Through, Blind, Counterbore, Countersink };

struct HoleSpec {
  HoleKind kind = HoleKind::Through;
  double radius = 2.0;
  double depth = 10.0;         // material to pass (through) or drilled depth (blind)
  bool drillPoint = true;      // blind: 118-degree cone at the bottom
  double counterRadius = 0.0;  // counterbore / countersink radius at the mouth
  double counterDepth = 0.0;   // counterbore depth
};

TopoDS_Shape makeHoleTool(const gp_Pnt& mouth, const gp_Dir& into, const HoleSpec& hole);

// A random hole kind and proportions for a hole of `radius` in material `thickness` thick;
// the counterbore or countersink stays within `maxMouthRadius`.
HoleSpec randomHole(SeededRandom& rng, double radius, double thickness, double maxMouthRadius,
                    bool allowBlind = true);

}  // namespace nvd::synth

namespace nvd::synth {
class SolidBuilder;
// Drills the same hole at every mouth in one boolean (the holes must not overlap).
bool drillHoles(SolidBuilder& part, const std::vector<gp_Pnt>& mouths, const gp_Dir& into,
                const HoleSpec& hole);
}  // namespace nvd::synth
