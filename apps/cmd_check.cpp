// `depbench check SUMMARY.json --baseline BASELINE.yaml [--junit FILE.xml]`: the CI gate.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "report/atomic_file.h"
#include "sim/strict_yaml.h"
#include "suites/gate.h"

namespace depbench::apps {
namespace {

struct CheckArgs {
  std::string summary;
  std::string baseline;
  std::string junit;
  bool force = false;
};

// A summary holds one group per planner label and scenario: kilobytes. 64 MiB is far above
// any real one and keeps /dev/zero-like input from reading without end.
constexpr std::size_t kMaxSummaryBytes = 64u * 1024u * 1024u;

int Check(const CheckArgs& args) {
  std::string text, error;
  if (!sim::yaml::ReadFile(args.summary, kMaxSummaryBytes, "summary", &text, &error)) {
    return BadInput(error);
  }
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return BadInput(args.summary + ": not JSON: " + e.what());
  }
  suites::Baseline baseline;
  if (!suites::LoadBaselineFile(args.baseline, &baseline, &error)) return BadInput(error);
  std::error_code ec;
  if (!args.junit.empty() && !args.force && std::filesystem::exists(args.junit, ec)) {
    return BadInput(args.junit + ": exists; pass --force to overwrite it");
  }
  std::vector<suites::GateResult> results;
  if (!suites::CheckSummary(summary, baseline, &results, &error)) {
    return BadInput(args.summary + ": " + error);
  }
  std::cout << suites::GateTable(results);
  if (!args.junit.empty()) {
    const std::string suite = summary.value("suite", std::string("suite"));
    if (!report::WriteFileAtomic(args.junit, suites::GateJUnitXml(results, suite), &error)) {
      return IoFailure(error);
    }
    std::cout << "junit: " << args.junit << "\n";
  }
  for (const suites::GateResult& r : results) {
    if (!r.passed) return kExitRegression;
  }
  return kExitOk;
}

}  // namespace

void AddCheckCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Compare a suite's summary.json with a baseline. A planner x scenario group regresses when "
      "the upper bound of its 95 % Wilson interval is below the baseline's min_success_rate "
      "(noise alone does not fail), when its median time exceeds max_median_time_s, or when it "
      "is missing. Exit 0 pass, 1 regression, 2 bad input (one line), 3 when --junit cannot be "
      "written. See docs/suites.md.");
  cmd->add_option("summary", args->summary, "summary.json written by `depbench suite`")->required();
  cmd->add_option("--baseline,-b", args->baseline, "Baseline YAML (scenarios/baselines/*.yaml)")
      ->required();
  cmd->add_option("--junit", args->junit, "Also write a JUnit XML report to this file");
  cmd->add_flag("--force", args->force, "Overwrite an existing --junit file");
  cmd->callback([args, exit_code] { *exit_code = Check(*args); });
}

}  // namespace depbench::apps
