#pragma once
// `nvd eval PRED_DIR GT_DIR`: one shape when GT_DIR holds a layout (itself or eval/), else
// one shape per subfolder of GT_DIR that holds one, matched by name to PRED_DIR/<name>
// (or PRED_DIR/<name>/eval). A prediction folder that is missing, or holds none of the
// layout files, is scored as an empty prediction (not skipped), as in the reference; a
// partial prediction layout is an error.
#include <string>
#include <vector>

#include "eval/report.h"

namespace nvd::eval {

struct DirectoryEvaluation {
  bool single_shape = false;
  std::vector<NamedShapeMetrics> shapes;  // sorted by name in folder mode
  std::vector<std::string> notes;         // e.g. "<name>: no prediction, scored empty"
};

DirectoryEvaluation evaluateDirectories(const std::string& predicted_dir, const std::string& truth_dir,
                                        const EvaluationOptions& options = {});

}  // namespace nvd::eval
