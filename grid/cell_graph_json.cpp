#include "grid/cell_graph_json.h"

#include <nlohmann/json.hpp>

namespace nvd::grid {

std::string cellGraphJson(const CellsResult& r, const CellsOptions& o) {
  nlohmann::json j;
  j["resolution"] = r.labels.resolution;
  j["band"] = o.band;
  j["components"] = r.components;
  j["min_cell_voxels"] = o.graph.min_cell_voxels;
  j["max_growth"] = o.graph.max_growth;
  j["contact_rule"] =
      "cells grow into band boundary voxels by <= max_growth 26-neighbour layers (ties: smaller id); contacts(a,b) = "
      "number of 26-neighbour voxel pairs labelled a and b after growth";
  j["cells"] = nlohmann::json::array();
  for (size_t c = 0; c < r.graph.cell_voxels.size(); ++c) j["cells"].push_back({{"id", c}, {"voxels", r.graph.cell_voxels[c]}});
  j["dropped"] = nlohmann::json::array();
  for (const auto& d : r.graph.dropped) j["dropped"].push_back({{"component", d.original_id}, {"voxels", d.voxels}});
  j["edges"] = nlohmann::json::array();
  for (const auto& e : r.graph.edges) j["edges"].push_back({{"a", e.a}, {"b", e.b}, {"contacts", e.contacts}});
  return j.dump(1) + "\n";
}

}  // namespace nvd::grid
