// Aggregating a suite's runs per planner label x scenario and per label overall:
// DIR/summary.json, summary.md, summary.csv and report.html. Reads the run files back from
// DIR/runs (sorted), so a resumed suite summarises exactly what is on disk.
// docs/suites.md defines every figure.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace depbench::report {

/// 95 % two-sided normal quantile, z = Phi^-1(0.975).
inline constexpr double kWilsonZ95 = 1.959963984540054;

struct Interval {
  double low = 0.0;
  double high = 1.0;
};

/// Wilson score interval of a binomial proportion: with p = s / n,
/// centre (p + z^2 / 2n) / (1 + z^2 / n), half-width z / (1 + z^2 / n) * sqrt(p (1 - p) / n +
/// z^2 / 4n^2). [0, 1] when n = 0. Clamped to [0, 1] against rounding.
Interval WilsonInterval(int successes, int n, double z = kWilsonZ95);

/// Median, quartiles and IQR by linear interpolation between order statistics (type 7, as
/// report::Percentile); NaN (null in JSON) for no values.
struct QuartileSummary {
  int n = 0;
  double median = 0.0;
  double q1 = 0.0;
  double q3 = 0.0;
  double iqr = 0.0;
};
QuartileSummary Quartiles(const std::vector<double>& values);

/// Reads every DIR/runs/<label>/<scenario>/trial_<k>.json and builds the summary:
/// {"suite": ..., "runs": N, "groups": [...], "overall": [...]}, each group with "planner"
/// (the label), "planner_name", "scenario", counts, success_rate, wilson_low/high, quartiles
/// of time_s, path_length_m, path_efficiency and min_clearance_m over successful runs,
/// spl (mean over all runs) and the timing figures under "cpu". False on a run file that
/// does not parse (the path and why).
bool SummarizeRuns(const std::string& dir, const std::string& suite_name, nlohmann::json* summary,
                   std::string* error);

/// The summary without any timing figure (the "cpu" objects dropped): what must be equal
/// between -j 1 and -j 2, or an interrupted and an uninterrupted suite.
nlohmann::json WithoutTiming(const nlohmann::json& summary);

std::string SummaryMarkdown(const nlohmann::json& summary);
std::string SummaryCsv(const nlohmann::json& summary);

/// A picture of one scenario for the suite page (report/html.h), path relative to DIR.
struct ReportPicture {
  std::string scenario;
  std::string file;  // relative to DIR
};

/// Writes summary.json, summary.md and summary.csv into `dir`, each atomically.
bool WriteSummaryFiles(const std::string& dir, const nlohmann::json& summary, std::string* error);

}  // namespace depbench::report
