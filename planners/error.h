// The error convention of every Validate and loader in depbench (planners, sim, report,
// suites): a function that can fail returns false and leaves one line saying what is wrong
// in *error, when error is not null.
#pragma once

#include <string>
#include <utility>

namespace depbench::planners {

/// Stores `message` in *error (when error is not null) and returns false, so that a check
/// reads `return Fail(error, "key: what is wrong");`.
inline bool Fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

}  // namespace depbench::planners
