#include "planners/params.h"

#include <algorithm>

namespace depbench::planners {
namespace {

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = (a[i - 1] == b[j - 1]) ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string NearestName(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = word.size() / 3 + 1;  // at most a third of the letters may differ
  for (const std::string& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_d) {  // ties keep the earlier candidate
      best_d = d;
      best = c;
    }
  }
  return best;
}

bool ApplyParams(std::span<const ParamBinding> bindings, const ParamMap& params,
                 std::string* error) {
  std::vector<std::string> names;
  names.reserve(bindings.size());
  for (const ParamBinding& b : bindings) names.emplace_back(b.name);
  for (const auto& [key, value] : params) {
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      if (error) {
        *error = "unknown parameter '" + key + "'";
        const std::string near = NearestName(key, names);
        if (!near.empty()) *error += " (did you mean '" + near + "'?)";
      }
      return false;
    }
  }
  for (const auto& [key, value] : params) {
    for (const ParamBinding& b : bindings) {
      if (key == b.name) *b.value = value;
    }
  }
  return true;
}

ParamMap ReadParams(std::span<const ParamBinding> bindings) {
  ParamMap out;
  for (const ParamBinding& b : bindings) out[b.name] = *b.value;
  return out;
}

}  // namespace depbench::planners
