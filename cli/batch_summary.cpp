#include "cli/batch_summary.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/number_text.h"
#include "io/output_file.h"

namespace nvd::cli::batch {

namespace fs = std::filesystem;

namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// One row's fields: index, name, input, status, exit_code, seconds, surfaces, curves, vertices,
// solid_valid, volume, message (empty where it does not apply).
std::vector<std::string> summaryFields(const BatchInput& input, const Outcome& o) {
  std::vector<std::string> f{std::to_string(input.index), input.name, input.path.string(), o.status,
                             o.exit_code ? std::to_string(*o.exit_code) : "",
                             o.seconds ? formatSeconds(*o.seconds) : ""};
  if (o.model) {
    f.push_back(std::to_string(o.model->surfaces));
    f.push_back(std::to_string(o.model->curves));
    f.push_back(std::to_string(o.model->vertices));
    f.push_back(o.model->solid_valid ? (*o.model->solid_valid ? "true" : "false") : "");
    f.push_back(o.model->volume ? nvd::numberText(*o.model->volume) : "");
  } else {
    f.insert(f.end(), 5, "");
  }
  f.push_back(o.message);
  return f;
}

const std::vector<std::string> kSummaryColumns{"index",    "name",   "input",    "status",      "exit_code", "seconds",
                                               "surfaces", "curves", "vertices", "solid_valid", "volume",    "message"};

// Statuses in the order the totals line lists them.
const std::vector<std::string> kStatuses{"ok", "skipped", "failed", "timeout", "interrupted", "not run"};

nlohmann::json outcomeJson(const BatchInput& input, const Outcome& o) {
  nlohmann::json j{{"index", input.index}, {"name", input.name}, {"input", input.path.string()}, {"status", o.status}};
  j["exit_code"] = o.exit_code ? nlohmann::json(*o.exit_code) : nlohmann::json();
  j["seconds"] = o.seconds ? nlohmann::json(*o.seconds) : nlohmann::json();
  if (o.model) {
    j["surfaces"] = o.model->surfaces;
    j["curves"] = o.model->curves;
    j["vertices"] = o.model->vertices;
    if (o.model->solid_valid) j["solid_valid"] = *o.model->solid_valid;
    if (o.model->volume) j["volume"] = *o.model->volume;
  }
  if (!o.message.empty()) j["message"] = o.message;
  return j;
}

}  // namespace

fs::path summaryPath(const fs::path& outdir, const Shard& shard) {
  if (!shard.given) return outdir / "summary.csv";
  return outdir / ("summary-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv");
}

void writeSummaryCsv(const fs::path& path, const std::vector<BatchInput>& inputs, const BatchRun& run) {
  const fs::path temp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    nvd::io::OutputFile out(temp.string());
    std::string header;
    for (const auto& c : kSummaryColumns) header += (header.empty() ? "" : ",") + c;
    out.text(header + "\n");
    for (size_t i = 0; i < inputs.size(); ++i) {
      std::string row;
      for (const auto& field : summaryFields(inputs[i], run.outcomes[i])) row += (row.empty() ? "" : ",") + csvField(field);
      out.text(row + "\n");
    }
    out.close();
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) throw nvd::Error(path.string() + ": cannot be written: " + ec.message());
}

std::map<std::string, int> statusCounts(const BatchRun& run) {
  std::map<std::string, int> counts;
  for (const auto& status : kStatuses) counts[status] = 0;
  for (const Outcome& o : run.outcomes) ++counts[o.status];
  return counts;
}

std::string totalsLine(const BatchRun& run, const Shard& shard, size_t list_size, const fs::path& csv) {
  const auto counts = statusCounts(run);
  std::string s = std::to_string(run.outcomes.size()) + " inputs";
  if (shard.given)
    s += " (shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + " of " +
         std::to_string(list_size) + ")";
  std::string parts;
  for (const auto& status : kStatuses)
    if (counts.at(status) > 0 || status == "ok")
      parts += (parts.empty() ? ": " : ", ") + std::to_string(counts.at(status)) + " " + status;
  return s + parts + " in " + formatSeconds(run.seconds) + " s; summary: " + csv.string();
}

void printSummaryTable(const std::vector<BatchInput>& inputs, const BatchRun& run, const std::string& totals) {
  size_t name_width = 4;
  for (const auto& input : inputs) name_width = std::max(name_width, input.name.size());
  std::printf("%-*s  %-11s %5s %8s %8s %6s %8s %6s %10s  %s\n", int(name_width), "name", "status", "exit", "seconds",
              "surfaces", "curves", "vertices", "solid", "volume", "message");
  for (size_t i = 0; i < inputs.size(); ++i) {
    const auto f = summaryFields(inputs[i], run.outcomes[i]);
    const std::string solid = f[9].empty() ? "-" : (f[9] == "true" ? "valid" : "no");
    auto dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
    std::printf("%-*s  %-11s %5s %8s %8s %6s %8s %6s %10s  %s\n", int(name_width), f[1].c_str(), f[3].c_str(),
                dash(f[4]).c_str(), dash(f[5]).c_str(), dash(f[6]).c_str(), dash(f[7]).c_str(), dash(f[8]).c_str(),
                solid.c_str(), dash(f[10]).c_str(), f[11].c_str());
  }
  std::printf("%s\n", totals.c_str());
}

void printSummaryJson(const std::vector<BatchInput>& inputs, const BatchRun& run, const Shard& shard,
                      const fs::path& outdir, const fs::path& csv) {
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < inputs.size(); ++i) rows.push_back(outcomeJson(inputs[i], run.outcomes[i]));
  nlohmann::json j{{"output", outdir.string()}, {"summary", csv.string()}, {"counts", statusCounts(run)},
                   {"seconds", run.seconds},    {"inputs", rows}};
  if (shard.given) j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  std::printf("%s\n", j.dump().c_str());
}

}  // namespace nvd::cli::batch
