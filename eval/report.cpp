#include "eval/report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace nvd::eval {

namespace {

std::optional<double> count(int n) { return double(n); }

nlohmann::ordered_json toJson(const MetricValues& values, bool integer_counts) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for (const auto& [key, value] : values) {
    if (!value) object[key] = nullptr;
    else if (integer_counts && key.rfind("n_", 0) == 0) object[key] = static_cast<long long>(*value);
    else object[key] = *value;
  }
  return object;
}

std::string formatValue(const std::optional<double>& value, int width = 9) {
  char buffer[64];
  if (value) std::snprintf(buffer, sizeof buffer, "%*.4f", width, *value);
  else std::snprintf(buffer, sizeof buffer, "%*s", width, "-");
  return buffer;
}

std::optional<double> valueOf(const MetricValues& values, const std::string& key) {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return std::nullopt;
}

std::string goodOverTotal(const MetricValues& values, char category, bool integers) {
  const auto good = valueOf(values, std::string("n_good_") + category);
  const auto total = valueOf(values, std::string("n_pred_") + category);
  char buffer[64];
  if (integers) std::snprintf(buffer, sizeof buffer, "%.0f/%.0f", good.value_or(0), total.value_or(0));
  else std::snprintf(buffer, sizeof buffer, "%.1f/%.1f", good.value_or(0), total.value_or(0));
  return buffer;
}

}  // namespace

MetricValues metricValues(const ShapeMetrics& m) {
  const CategoryMetrics* categories[3] = {&m.vertices, &m.curves, &m.surfaces};
  const char suffix[3] = {'v', 'c', 's'};
  MetricValues values;
  auto add = [&](const std::string& key, std::optional<double> value) { values.emplace_back(key, value); };
  for (int k = 0; k < 3; ++k) add(std::string("cd_") + suffix[k], categories[k]->chamfer);
  for (int k = 0; k < 3; ++k) add(std::string("f1_") + suffix[k], categories[k]->f1);
  for (int k = 0; k < 3; ++k) add(std::string("p_") + suffix[k], categories[k]->precision);
  for (int k = 0; k < 3; ++k) add(std::string("r_") + suffix[k], categories[k]->recall);
  add("fe_f1", m.fe.f1);
  add("ev_f1", m.ev.f1);
  add("fe_p", m.fe.precision);
  add("fe_r", m.fe.recall);
  add("ev_p", m.ev.precision);
  add("ev_r", m.ev.recall);
  for (int k = 0; k < 3; ++k) add(std::string("n_pred_") + suffix[k], count(categories[k]->n_pred));
  for (int k = 0; k < 3; ++k) add(std::string("n_gt_") + suffix[k], count(categories[k]->n_gt));
  for (int k = 0; k < 3; ++k) add(std::string("n_good_") + suffix[k], count(categories[k]->n_good));
  return values;
}

MetricValues meanMetricValues(const std::vector<MetricValues>& rows) {
  if (rows.empty()) return {};
  MetricValues mean = rows.front();
  for (size_t k = 0; k < mean.size(); ++k) {
    double sum = 0.0;
    int defined = 0;
    for (const MetricValues& row : rows)
      if (row[k].second) {
        sum += *row[k].second;
        ++defined;
      }
    mean[k].second = defined > 0 ? std::optional<double>(sum / defined) : std::nullopt;
  }
  return mean;
}

std::string shapeJson(const ShapeMetrics& metrics) { return toJson(metricValues(metrics), true).dump(2); }

std::string folderJson(const std::vector<NamedShapeMetrics>& shapes) {
  nlohmann::ordered_json out;
  out["shapes"] = nlohmann::ordered_json::array();
  std::vector<MetricValues> rows;
  for (const auto& shape : shapes) {
    rows.push_back(metricValues(shape.metrics));
    nlohmann::ordered_json row = toJson(rows.back(), true);
    row["name"] = shape.name;
    out["shapes"].push_back(row);
  }
  out["mean"] = toJson(meanMetricValues(rows), false);
  out["shape_count"] = shapes.size();
  return out.dump(2);
}

std::string shapeTable(const ShapeMetrics& metrics) {
  const MetricValues values = metricValues(metrics);
  std::string out = "              vertices    curves  surfaces\n";
  const std::pair<const char*, const char*> lines[] = {
      {"chamfer     ", "cd_"}, {"precision   ", "p_"}, {"recall      ", "r_"}, {"F1          ", "f1_"}};
  for (const auto& [label, prefix] : lines) {
    out += label;
    for (char c : {'v', 'c', 's'}) out += " " + formatValue(valueOf(values, std::string(prefix) + c));
    out += "\n";
  }
  char buffer[128];
  out += "good/total  ";
  for (char c : {'v', 'c', 's'}) {
    std::snprintf(buffer, sizeof buffer, " %9s", goodOverTotal(values, c, true).c_str());
    out += buffer;
  }
  out += "\nGT count    ";
  for (char c : {'v', 'c', 's'}) {
    std::snprintf(buffer, sizeof buffer, " %9.0f", valueOf(values, std::string("n_gt_") + c).value_or(0));
    out += buffer;
  }
  out += "\nFE F1 " + formatValue(metrics.fe.f1, 0) + "   EV F1 " + formatValue(metrics.ev.f1, 0) + "\n";
  return out;
}

std::string folderTable(const std::vector<NamedShapeMetrics>& shapes) {
  size_t name_width = 5;
  for (const auto& s : shapes) name_width = std::max(name_width, s.name.size());
  const char* keys[] = {"cd_v", "cd_c", "cd_s", "f1_v", "f1_c", "f1_s", "fe_f1", "ev_f1"};
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "%-*s", int(name_width), "shape");
  std::string out = buffer;
  for (const char* key : keys) {
    std::snprintf(buffer, sizeof buffer, " %9s", key);
    out += buffer;
  }
  out += "   good/total v, c, s\n";
  std::vector<MetricValues> rows;
  auto addRow = [&](const std::string& name, const MetricValues& values, bool integers) {
    std::snprintf(buffer, sizeof buffer, "%-*s", int(name_width), name.c_str());
    out += buffer;
    for (const char* key : keys) out += " " + formatValue(valueOf(values, key));
    out += "   " + goodOverTotal(values, 'v', integers) + ", " + goodOverTotal(values, 'c', integers) + ", " +
           goodOverTotal(values, 's', integers) + "\n";
  };
  for (const auto& shape : shapes) {
    rows.push_back(metricValues(shape.metrics));
    addRow(shape.name, rows.back(), true);
  }
  addRow("mean", meanMetricValues(rows), false);
  return out;
}

std::string matchTable(const ShapeMetrics& metrics) {
  std::string out = "kind     predicted  truth      cost\n";
  const std::pair<const char*, const CategoryMetrics*> categories[] = {
      {"vertex", &metrics.vertices}, {"curve", &metrics.curves}, {"surface", &metrics.surfaces}};
  char buffer[128];
  for (const auto& [kind, category] : categories)
    for (size_t i = 0; i < category->match.size(); ++i) {
      const int truth = category->match[i];
      if (truth >= 0)
        std::snprintf(buffer, sizeof buffer, "%-8s %9zu %6d %9.4f\n", kind, i, truth, category->matched_cost[i]);
      else
        std::snprintf(buffer, sizeof buffer, "%-8s %9zu %6s %9s\n", kind, i, "-", "-");
      out += buffer;
    }
  return out;
}

}  // namespace nvd::eval
