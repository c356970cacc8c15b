#pragma once
// nvd batch's summary: the CSV beside the outputs, the totals line, and the table or JSON
// line it prints at the end.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli/batch_inputs.h"
#include "cli/batch_runner.h"

namespace nvd::cli::batch {

// OUTDIR/summary.csv, or summary-<i>-of-<n>.csv for a shard.
std::filesystem::path summaryPath(const std::filesystem::path& outdir, const Shard& shard);

// Written to a temporary name and renamed, so a reader never sees half a file.
void writeSummaryCsv(const std::filesystem::path& path, const std::vector<BatchInput>& inputs, const BatchRun& run);

// How many outcomes have each status (every status present, zero or not).
std::map<std::string, int> statusCounts(const BatchRun& run);

// "12 inputs: 10 ok, 2 failed in 31.0 s; summary: OUTDIR/summary.csv".
std::string totalsLine(const BatchRun& run, const Shard& shard, size_t list_size, const std::filesystem::path& csv);

void printSummaryTable(const std::vector<BatchInput>& inputs, const BatchRun& run, const std::string& totals);
void printSummaryJson(const std::vector<BatchInput>& inputs, const BatchRun& run, const Shard& shard,
                      const std::filesystem::path& outdir, const std::filesystem::path& csv);

}  // namespace nvd::cli::batch
