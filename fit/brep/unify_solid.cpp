#include "fit/brep/unify_solid.h"

#include <Standard_Failure.hxx>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "core/number_text.h"
#include "fit/brep/unify_faces.h"
#include "fit/brep/unify_faces_per_surface.h"

namespace nvd::fit {

namespace {

// UnifySameDomain over `solid` (via_step: on its STEP round trip), with its check; nullopt when
// it failed or its result does not check with the same volume (`why` says which).
std::optional<std::pair<TopoDS_Shape, SolidCheck>> unifiedChecked(const TopoDS_Shape& solid, const SolidCheck& check,
                                                                  double max_seconds, bool via_step, std::string& why) {
  const std::optional<TopoDS_Shape> unified = unifyFacesWithTimeLimit(solid, max_seconds, why, via_step);
  if (!unified) {
    why = " " + why;
    return std::nullopt;
  }
  try {
    SolidCheck uc = checkSolid(*unified);
    const double change = std::abs(uc.volume - check.volume) / std::max(1e-12, std::abs(check.volume));
    if (uc.valid && change <= kMaxRepairVolumeChange) return std::make_pair(*unified, uc);
    why = "'s result failed the check (" + (uc.valid ? "volume changed by " + numberText(100 * change) + " %" : uc.problem) + ")";
  } catch (const Standard_Failure&) {
    why = " raised";
  }
  return std::nullopt;
}

}  // namespace

// Step 6, surface by surface: each surface's split faces merged on their own, kept when the
// solid still checks with the same volume. Returns whether OCC stalled on a surface's group.
bool unifyEachSurface(TopoDS_Shape& solid, SolidCheck& check, const SolidOptions& o, SolidResult& result,
                      std::string& note) {
  std::string why;
  const std::optional<SurfaceUnifyResult> grouped =
      unifyFacesPerSurface(solid, o.max_unify_group_seconds, o.max_unify_seconds, why);
  if (!grouped) {
    note += "; merging the faces of each surface failed (" + why + ")";
    return true;
  }
  if (grouped->merged > 0) {
    const SolidCheck gc = checkSolid(grouped->shape);
    const double change = std::abs(gc.volume - check.volume) / std::max(1e-12, std::abs(check.volume));
    if (gc.valid && change <= kMaxRepairVolumeChange) {
      solid = grouped->shape;
      check = gc;
      result.merged_surfaces = grouped->merged;
      note += "; merged the faces of " + std::to_string(grouped->merged) + " of " + std::to_string(grouped->groups) +
              " split surfaces (" + std::to_string(grouped->faces_before) + " -> " +
              std::to_string(grouped->faces_after) + " faces)";
    } else {
      note += "; the faces merged surface by surface failed the check (" +
              (gc.valid ? "volume changed by " + numberText(100 * change) + " %" : gc.problem) + ")";
    }
  }
  if (grouped->left_out > 0)
    note += "; " + std::to_string(grouped->left_out) + " surfaces' faces not merged (OCC stalled on them)";
  return grouped->left_out > 0;
}

// Step 6 over the whole solid, which also joins split edges: one attempt on the solid as built;
// when that fails, one on its STEP round trip. Skipped where a surface's group stalled (the
// whole solid stalls on it too: the shipped flange spent its 10 s there and merged nothing).
void unifyWholeSolid(TopoDS_Shape& solid, SolidCheck& check, const SolidOptions& o, bool group_stalled,
                     SolidResult& result, std::string& note) {
  if (group_stalled) {
    note += "; UnifySameDomain over the whole solid skipped (it stalls where a surface's faces did)";
    return;
  }
  if (check.faces > o.max_unify_faces) {
    note += "; UnifySameDomain skipped (" + std::to_string(check.faces) + " faces > " +
            std::to_string(o.max_unify_faces) + "), kept the split faces";
    return;
  }
  std::string why, step_why;
  auto unified = unifiedChecked(solid, check, o.max_unify_seconds, false, why);
  if (!unified) {
    unified = unifiedChecked(solid, check, o.max_unify_seconds, true, step_why);
    if (unified) note += "; UnifySameDomain" + why + ", unified after a STEP round trip";
  }
  if (unified) {
    solid = unified->first;
    check = unified->second;
    result.unified = true;
  } else {
    note += "; UnifySameDomain" + why + " (after a STEP round trip:" + step_why + "), kept the split faces";
  }
}

}  // namespace nvd::fit
