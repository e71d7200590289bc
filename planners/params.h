// Named numeric parameters, so scenario files and `--set` can reach any planner's
// config struct without the planner knowing about YAML or the command line.
#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depbench::planners {

/// Parameter name -> value. Booleans are 0 or 1. Ordered, so output is deterministic.
using ParamMap = std::map<std::string, double>;

/// Binds one name to one field of a config struct.
struct ParamBinding {
  const char* name;
  double* value;      // bool parameters bind through a double shadow, see BoolParam
  const char* doc;    // one line: meaning, unit, default
};

/// Writes `params` into the bound fields. An unknown name fails with a message naming it and
/// the nearest known name; nothing is written then. Values are not checked here: the config
/// struct's Validate() does that after.
bool ApplyParams(std::span<const ParamBinding> bindings, const ParamMap& params,
                 std::string* error);

/// Reads the bound fields back, e.g. to print the effective configuration.
ParamMap ReadParams(std::span<const ParamBinding> bindings);

/// The nearest of `candidates` to `word` by edit distance, or "" when none is close
/// (more than a third of the word's letters differ).
std::string NearestName(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace depbench::planners
