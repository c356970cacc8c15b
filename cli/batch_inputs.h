#pragma once
// nvd batch's list of inputs: reading it, naming each input's output folder, and the shard a
// run takes of it.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace nvd::cli::batch {

struct BatchInput {
  size_t index = 0;  // position among the list's entries (blank lines and comments not counted)
  int line = 0;
  std::filesystem::path path;  // absolute, lexically normal: what the child is given
  std::string name;            // output folder and log name
};

struct Shard {
  int index = 0, count = 1;
  bool given = false;
};

// "i/n" (empty: the whole list); throws nvd::Error naming --shard when malformed.
Shard parseShard(const std::string& text);

// One input path a line; blank lines and lines starting with # are skipped; relative paths
// are relative to the list's folder. Throws on a missing or empty list and on duplicates.
std::vector<BatchInput> readInputList(const std::string& list_path);

// Gives every input its output folder name (see batch_inputs.cpp).
void assignNames(std::vector<BatchInput>& inputs);

std::vector<BatchInput> selectShard(const std::vector<BatchInput>& inputs, const Shard& shard);

// `s` without leading and trailing blanks (spaces, tabs, line ends).
std::string trimBlanks(const std::string& s);

}  // namespace nvd::cli::batch
