#include "eval/evaluate_directories.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"

namespace fs = std::filesystem;

namespace nvd::eval {

DirectoryEvaluation evaluateDirectories(const std::string& predicted_dir, const std::string& truth_dir,
                                        const EvaluationOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(truth_dir, ec)) throw Error(truth_dir + ": no such directory");
  if (!fs::is_directory(predicted_dir, ec)) throw Error(predicted_dir + ": no such directory");

  DirectoryEvaluation result;
  if (findLayoutDirectory(truth_dir)) {
    result.single_shape = true;
    const EvaluationLayout truth = readEvaluationLayout(truth_dir);
    const EvaluationLayout predicted = readEvaluationLayout(predicted_dir);
    result.shapes.push_back({fs::path(truth_dir).filename().string(), evaluateShape(predicted, truth, options)});
    return result;
  }

  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(truth_dir, ec)) {
    if (!entry.is_directory(ec)) continue;
    if (findLayoutDirectory(entry.path().string())) names.push_back(entry.path().filename().string());
    else result.notes.push_back(entry.path().string() + ": no evaluation layout, not a shape");
  }
  if (ec) throw Error(truth_dir + ": cannot list (" + ec.message() + ")");
  if (names.empty()) throw Error(truth_dir + ": no evaluation layout and no shape subfolders with one");
  std::sort(names.begin(), names.end());

  for (const std::string& name : names) {
    const EvaluationLayout truth = readEvaluationLayout((fs::path(truth_dir) / name).string());
    const fs::path predicted_path = fs::path(predicted_dir) / name;
    EvaluationLayout predicted;
    if (fs::is_directory(predicted_path, ec) && findLayoutDirectory(predicted_path.string())) {
      predicted = readEvaluationLayout(predicted_path.string());
    } else {
      result.notes.push_back(name + ": no prediction, scored empty");
    }
    result.shapes.push_back({name, evaluateShape(predicted, truth, options)});
  }
  return result;
}

}  // namespace nvd::eval
