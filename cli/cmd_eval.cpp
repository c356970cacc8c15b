#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "core/error.h"
#include "eval/evaluate_directories.h"

namespace {

struct EvalArguments {
  std::string predicted_dir;
  std::string truth_dir;
  bool json = false;
  bool reference_integer_costs = false;
  bool matches = false;
};

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<EvalArguments>();
  auto* cmd = app.add_subcommand(
      "eval", "Score predicted primitives against ground truth (Chamfer, matched P/R/F1, FE/EV topology)");
  cmd->add_option("PRED_DIR", args->predicted_dir, "prediction layout, or folder of <name>/ (or <name>/eval/)")
      ->required();
  cmd->add_option("GT_DIR", args->truth_dir, "ground-truth layout, or folder with one subfolder per shape")->required();
  auto* json = cmd->add_flag("--json", args->json, "print JSON instead of a table");
  cmd->add_flag("--reference-int-costs", args->reference_integer_costs,
                "match on int(1e4*cost) like the reference code instead of the double costs");
  cmd->add_flag("--matches", args->matches,
                "also list each predicted primitive's matched ground-truth index and cost (one shape, table only)")
      ->excludes(json);
  cmd->callback([args] {
    nvd::eval::EvaluationOptions options;
    options.reference_integer_costs = args->reference_integer_costs;
    const nvd::eval::DirectoryEvaluation result =
        nvd::eval::evaluateDirectories(args->predicted_dir, args->truth_dir, options);
    for (const std::string& note : result.notes) std::fprintf(stderr, "nvd eval: %s\n", note.c_str());
    std::string text;
    if (result.single_shape)
      text = args->json ? nvd::eval::shapeJson(result.shapes.front().metrics)
                        : nvd::eval::shapeTable(result.shapes.front().metrics);
    else
      text = args->json ? nvd::eval::folderJson(result.shapes) : nvd::eval::folderTable(result.shapes);
    if (args->matches) {
      if (!result.single_shape) throw nvd::Error("--matches lists one shape; PRED_DIR and GT_DIR hold several");
      text += nvd::eval::matchTable(result.shapes.front().metrics);
    }
    std::fputs(text.c_str(), stdout);
    if (!text.empty() && text.back() != '\n') std::fputc('\n', stdout);
  });
});

}  // namespace
