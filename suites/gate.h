// The CI regression gate: a suite's summary.json against a committed baseline.
//
// Rule: a group (planner label x scenario) regresses when the upper end of its 95 % Wilson
// interval is below the baseline's min_success_rate, i.e. when even the most favourable
// reading of the trials rules the minimum out. Noise alone then fails CI in at most about
// 2.5 % of runs of a planner that truly meets the minimum; the price is that with n trials
// a drop is only caught once the success count falls below MinPassingSuccesses(n, min).
// A group of the baseline missing from the summary fails; a median time over
// max_median_time_s fails. docs/suites.md gives the table of passing counts.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace depbench::suites {

struct BaselineEntry {
  std::string planner;   // label as in the summary
  std::string scenario;
  /// Minimum success rate in [0, 1].
  double min_success_rate = 0.0;
  /// Optional cap on the group's median time of successful runs, s.
  std::optional<double> max_median_time_s;
  std::string where;  // "file:line:column" of the entry
};

struct Baseline {
  std::string source;
  std::vector<BaselineEntry> entries;
};

/// Strict YAML: {groups: [{planner, scenario, min_success_rate, max_median_time_s?}]},
/// (planner, scenario) unique. False with one "file:line:column: key: ..." line.
bool LoadBaselineFile(const std::string& path, Baseline* baseline, std::string* error);
bool LoadBaselineString(std::string_view text, const std::string& source, Baseline* baseline,
                        std::string* error);

/// The lowest success count out of n whose Wilson upper bound is still >= min_rate (it
/// passes the gate); 0 when every count passes.
int MinPassingSuccesses(int n, double min_rate);

struct GateResult {
  std::string planner;
  std::string scenario;
  bool passed = false;
  /// Why it failed ("" when passed), or what it measured.
  std::string reason;
  int n = 0;
  int successes = 0;
  double success_rate = 0.0;
  double wilson_high = 0.0;
  double min_success_rate = 0.0;
  int min_passing_successes = 0;  // at this n
};

/// Checks each baseline entry against the summary's groups. False with a message when the
/// summary is malformed (missing "groups", wrong types): that is bad input, not a regression.
bool CheckSummary(const nlohmann::json& summary, const Baseline& baseline,
                  std::vector<GateResult>* results, std::string* error);

/// The results as a fixed-width table (one line per group, then a count line).
std::string GateTable(const std::vector<GateResult>& results);

/// JUnit XML: one testsuite "depbench.check", one testcase per group (classname the planner,
/// name planner/scenario), a <failure> with the reason for each regressed group. Escaped.
std::string GateJUnitXml(const std::vector<GateResult>& results, const std::string& suite_name);

}  // namespace depbench::suites
