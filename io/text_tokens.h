#pragma once
// Locale-independent number parsing and tokenising for the text formats.
#include <cstdint>
#include <string_view>
#include <vector>

namespace nvd::io {

// Splits on spaces, tabs, and (when `commas` is set) ',' and ';' as well.
void splitTokens(std::string_view line, std::vector<std::string_view>& tokens, bool commas = false);
// Whole-token parses; "nan"/"inf" are accepted so validation can name them precisely.
bool parseDouble(std::string_view token, double& value);
// Parses straight to float so a float written in shortest form reads back bit-exactly.
bool parseFloat(std::string_view token, float& value);
bool parseInt64(std::string_view token, int64_t& value);
// First non-blank character, or '\0' for a blank line.
char firstNonBlank(std::string_view line);

}  // namespace nvd::io
