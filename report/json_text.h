// Parsing JSON that a user may hand us (run.json, trial files, shard records): a syntax error
// is one "path:line:column: ..." line, like every other bad input.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

namespace depbench::report {

/// 1-based line and column of the byte at 0-based offset `offset` of `text` (an offset past
/// the end gives the position just after the last byte). Columns count bytes.
std::pair<std::size_t, std::size_t> LineColumn(std::string_view text, std::size_t offset);

/// Parses `text`, read from `path`. On a syntax error: false and `*error` =
/// "path:line:column: not valid JSON: <what the parser saw>".
bool ParseJsonText(const std::string& path, const std::string& text, nlohmann::json* out,
                   std::string* error);

}  // namespace depbench::report
