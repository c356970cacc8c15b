#pragma once
// Flat metric rows, their mean over shapes, and the JSON / table renderings used by
// `nvd eval`. Excluded values (nullopt) print as JSON null or "-" and are left out of means:
// the mean of a key is over the shapes where it is defined.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eval/metrics.h"

namespace nvd::eval {

// Keys, in order: cd_v cd_c cd_s f1_v f1_c f1_s p_v p_c p_s r_v r_c r_s fe_f1 ev_f1
// fe_p fe_r ev_p ev_r n_pred_v n_pred_c n_pred_s n_gt_v n_gt_c n_gt_s n_good_v n_good_c n_good_s.
using MetricValues = std::vector<std::pair<std::string, std::optional<double>>>;

struct NamedShapeMetrics {
  std::string name;
  ShapeMetrics metrics;
};

MetricValues metricValues(const ShapeMetrics& metrics);
MetricValues meanMetricValues(const std::vector<MetricValues>& rows);

// One JSON object (counts as integers).
std::string shapeJson(const ShapeMetrics& metrics);
// {"shapes": [{"name": ..., <keys>}...], "mean": {<keys>}, "shape_count": N}
std::string folderJson(const std::vector<NamedShapeMetrics>& shapes);

std::string shapeTable(const ShapeMetrics& metrics);
std::string folderTable(const std::vector<NamedShapeMetrics>& shapes);

// One line per predicted primitive: category, its index in the prediction, the ground-truth
// index it was matched to (or -) and the match's cost, so a user sees which primitives are
// extra or misplaced rather than only the means.
std::string matchTable(const ShapeMetrics& metrics);

}  // namespace nvd::eval
