#include "report/json_text.h"

namespace depbench::report {

std::pair<std::size_t, std::size_t> LineColumn(std::string_view text, std::size_t offset) {
  const std::size_t end = offset < text.size() ? offset : text.size();
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

bool ParseJsonText(const std::string& path, const std::string& text, nlohmann::json* out,
                   std::string* error) {
  try {
    *out = nlohmann::json::parse(text);
    return true;
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based: the byte the parser stopped at.
    const auto [line, column] = LineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    // The parser's own text after its "parse error at line L, column C: " prefix.
    std::string what = e.what();
    const std::size_t colon = what.find(": ", what.find("column"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    if (error) {
      *error = path + ":" + std::to_string(line) + ":" + std::to_string(column) +
               ": not valid JSON: " + what;
    }
    return false;
  }
}

}  // namespace depbench::report
