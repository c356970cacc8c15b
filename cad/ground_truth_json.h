#pragma once
// gt.json: the typed parameters of every primitive (canonical frame), the incidences, the
// primitive-id convention and the user<->canonical transform, for the eval and fit stages.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "cad/ground_truth.h"

namespace nvd::cad {

nlohmann::json groundTruthToJson(const GroundTruth& gt, const std::string& source_path = "");

}  // namespace nvd::cad
