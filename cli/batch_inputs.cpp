#include "cli/batch_inputs.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>

#include "core/error.h"

namespace nvd::cli::batch {

namespace fs = std::filesystem;

namespace {

// Longest output folder name: well under NAME_MAX (255) with room for ".partial-<pid>".
constexpr size_t kMaxNameLength = 150;

bool parseNonNegativeInt(const std::string& text, int& value) {
  if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), ::isdigit)) return false;
  value = std::stoi(text);
  return true;
}

// Duplicates are found by the file they name (symbolic links and `..` resolved) where it
// exists, by the normalized path otherwise.
std::string identityOf(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.string() : canonical.string();
}

std::string safeComponent(const std::string& text) {
  std::string s;
  for (const char c : text) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  if (s.empty() || s[0] == '.') s = "_" + s;  // never hidden, never "." or ".."
  return s;
}

std::string hashSuffix(const std::string& text) {  // FNV-1a: stable across runs and machines
  uint32_t h = 2166136261u;
  for (const char c : text) h = (h ^ uint8_t(c)) * 16777619u;
  char buffer[9];
  std::snprintf(buffer, sizeof buffer, "%08x", h);
  return buffer;
}

// The input's stem preceded by its `depth` nearest folders, joined by '-'.
std::string nameAtDepth(const fs::path& path, size_t depth) {
  std::vector<std::string> folders;
  for (const auto& part : path.parent_path().relative_path()) folders.push_back(part.string());
  std::string name;
  for (size_t i = folders.size() - std::min(depth, folders.size()); i < folders.size(); ++i)
    name += safeComponent(folders[i]) + "-";
  return name + safeComponent(path.stem().string());
}

size_t folderCount(const fs::path& path) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& part : path.parent_path().relative_path()) ++n;
  return n;
}

std::string lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string trimBlanks(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

Shard parseShard(const std::string& text) {
  Shard shard;
  if (text.empty()) return shard;
  const size_t slash = text.find('/');
  const std::string usage = "--shard " + text + ": ";
  if (slash == std::string::npos || !parseNonNegativeInt(text.substr(0, slash), shard.index) ||
      !parseNonNegativeInt(text.substr(slash + 1), shard.count))
    throw nvd::Error(usage + "expected i/n with whole numbers, e.g. 0/4");
  if (shard.count < 1) throw nvd::Error(usage + "the shard count n must be at least 1");
  if (shard.index >= shard.count)
    throw nvd::Error(usage + "the shard index is 0-based and must be below n = " + std::to_string(shard.count));
  shard.given = true;
  return shard;
}

std::vector<BatchInput> readInputList(const std::string& list_path) {
  std::error_code ec;
  if (!fs::exists(list_path, ec)) throw nvd::Error(list_path + ": file not found");
  if (fs::is_directory(list_path, ec)) throw nvd::Error(list_path + ": is a folder, expected a list file");
  std::ifstream in(list_path);
  if (!in) throw nvd::Error(list_path + ": cannot be read");
  const fs::path base = fs::absolute(fs::path(list_path)).parent_path();
  std::vector<BatchInput> inputs;
  std::map<std::string, int> first_line_of;
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string text = trimBlanks(raw);
    if (text.empty() || text[0] == '#') continue;  // only whole-line comments: paths may hold '#'
    BatchInput input;
    input.index = inputs.size();
    input.line = line;
    input.path = (fs::path(text).is_absolute() ? fs::path(text) : base / text).lexically_normal();
    const auto [it, inserted] = first_line_of.emplace(identityOf(input.path), line);
    if (!inserted)
      throw nvd::Error(list_path + ":" + std::to_string(line) + ": duplicate input " + input.path.string() +
                       " (first on line " + std::to_string(it->second) + ")");
    inputs.push_back(std::move(input));
  }
  if (in.bad()) throw nvd::Error(list_path + ": read error");
  if (inputs.empty()) throw nvd::Error(list_path + ": no inputs (only blank lines and # comments)");
  return inputs;
}

// Names are "<parent folder>-<stem>"; inputs whose names collide (compared ignoring case, for
// case-insensitive shared file systems) take more folders until they differ, and a hash of
// the path when folders cannot tell them apart. Depends only on the whole list's paths, never
// on order or sharding, so every shard of a list agrees on every name.
void assignNames(std::vector<BatchInput>& inputs) {
  std::vector<size_t> depth(inputs.size(), 1);
  auto build = [&](size_t i) {
    std::string name = nameAtDepth(inputs[i].path, depth[i]);
    if (name.size() > kMaxNameLength)
      name = name.substr(name.size() - kMaxNameLength) + "-" + hashSuffix(inputs[i].path.string());
    return name;
  };
  auto groups = [&] {
    std::map<std::string, std::vector<size_t>> by_name;
    for (size_t i = 0; i < inputs.size(); ++i) by_name[lowercase(inputs[i].name)].push_back(i);
    return by_name;
  };
  for (size_t i = 0; i < inputs.size(); ++i) inputs[i].name = build(i);
  for (bool deepened = true; deepened;) {
    deepened = false;
    for (const auto& [name, members] : groups()) {
      if (members.size() < 2) continue;
      for (size_t i : members)
        if (depth[i] < folderCount(inputs[i].path)) ++depth[i], deepened = true;
    }
    for (size_t i = 0; i < inputs.size(); ++i) inputs[i].name = build(i);
  }
  for (const auto& [name, members] : groups())
    if (members.size() > 1 || name == "logs")  // OUTDIR/logs holds the logs
      for (size_t i : members) inputs[i].name += "-" + hashSuffix(inputs[i].path.string());
  for (const auto& [name, members] : groups())
    if (members.size() > 1)
      throw nvd::Error(inputs[members[0]].path.string() + " and " + inputs[members[1]].path.string() +
                       ": cannot be given distinct output names");
}

std::vector<BatchInput> selectShard(const std::vector<BatchInput>& inputs, const Shard& shard) {
  std::vector<BatchInput> selected;
  for (const BatchInput& input : inputs)
    if (input.index % size_t(shard.count) == size_t(shard.index)) selected.push_back(input);
  return selected;
}

}  // namespace nvd::cli::batch
