// The HTML reports: DIR/report.html of `depbench run` (one scenario, one or more planners) and
// of `depbench suite` (success rates over many trials). Each is one page with its pictures
// embedded as base64 data: URIs, so the single file can be mailed or attached to a CI job.
// No date, host or timing outside the CPU tables goes in, and those tables hold exactly the
// numbers given: the same inputs give the same bytes. docs/report.md describes the pages.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/metrics.h"
#include "report/plot/plot.h"
#include "report/suite_summary.h"
#include "sim/run_record.h"
#include "sim/scenario.h"

namespace depbench::report {

struct HtmlOptions {
  /// Show pictures. Off: the page has the tables only (as for `--no-png`).
  bool pictures = true;
  /// Suite page only: embed the comparison PNGs (true) or link them by their DIR-relative
  /// path (false, smaller page that needs its folder). The run page always embeds: its
  /// pictures are few, and a page that travels alone is the point of it.
  bool embed_pictures = true;
  /// Suite page only: with more scenarios than this, pictures are never embedded: each
  /// scenario shows a thumbnail (SuitePicture::thumbnail, else its full picture shrunk)
  /// linking its full picture, and the per-scenario sections give way to the one results
  /// table that sorts and filters, so the page grows by about 2 KB per planner x scenario,
  /// not by a picture. 20: twenty embedded comparisons (about 110 KB each, 4/3 more as base64)
  /// keep the page near 3 MB, still quick to open and mail.
  int max_embedded_scenarios = 20;
  /// Show the CPU tables. Off: the page holds no timing at all, so it is a pure function of
  /// the binary, scenario and seed and can be compared byte for byte between machines.
  bool timing = true;
  /// Options for pictures the run page renders itself (WriteRunReportHtml).
  PlotOptions plot;
  /// Replaces the page's heading and <title>; "" = made from the scenario or suite name.
  std::string title;
};

/// PNG bytes for the run page. Empty vectors are left out of the page.
struct RunReportPictures {
  /// The comparison picture (several runs) or the trajectory picture (one run).
  std::vector<unsigned char> overview_png;
  /// Per run, in the order of the runs: its own trajectory picture (shown folded when there
  /// is a comparison) and its time series. Either list may be empty or shorter.
  std::vector<std::vector<unsigned char>> trajectory_png;
  std::vector<std::vector<unsigned char>> timeseries_png;
};

/// Renders RunReportPictures for `runs` (comparison + trajectories + time series with
/// `plot`; a single run gets its trajectory as the overview and no duplicate).
bool RenderRunReportPictures(const sim::Scenario& scenario,
                             const std::vector<const sim::RunRecord*>& runs,
                             const PlotOptions& plot, RunReportPictures* pictures,
                             std::string* error);

/// The run page: heading (scenario, planners, seed), overview picture, a metrics table
/// (one column per run), a CPU table laid out like the paper's Table 1, the time series,
/// each run's trajectory and its planner parameters. `runs`, `metrics` and `cpu` are
/// parallel (same length, same order; no null run); `options.pictures` false drops the
/// pictures. Empty string when the lengths differ.
std::string RunReportHtml(const sim::Scenario& scenario,
                          const std::vector<const sim::RunRecord*>& runs,
                          const std::vector<RunMetrics>& metrics,
                          const std::vector<CpuMetrics>& cpu, const RunReportPictures& pictures,
                          const HtmlOptions& options);

/// Renders the pictures (when options.pictures) and writes the run page atomically.
/// False with a message when the inputs disagree in length, a picture fails or the write fails.
bool WriteRunReportHtml(const std::string& path, const sim::Scenario& scenario,
                        const std::vector<const sim::RunRecord*>& runs,
                        const std::vector<RunMetrics>& metrics,
                        const std::vector<CpuMetrics>& cpu, const HtmlOptions& options,
                        std::string* error);

/// As above with pictures already rendered (e.g. read back from the run folders, so the
/// command does not draw them twice).
bool WriteRunReportHtml(const std::string& path, const sim::Scenario& scenario,
                        const std::vector<const sim::RunRecord*>& runs,
                        const std::vector<RunMetrics>& metrics,
                        const std::vector<CpuMetrics>& cpu, const RunReportPictures& pictures,
                        const HtmlOptions& options, std::string* error);

/// One comparison picture of a suite's scenario: PNG bytes to embed, or a path relative to
/// the page's folder to link (or, with embed_pictures, to read and embed).
struct SuitePicture {
  std::string scenario;
  std::vector<unsigned char> png;
  std::string file;
  /// A small version (DIR-relative) shown instead when pictures are linked; "" = none.
  std::string thumbnail = {};
  /// The success-against-difficulty figure, not a scenario's comparison (scenario unused).
  bool difficulty = false;
};

/// The suite page from SummarizeRuns()'s JSON: a success-rate matrix (planner x scenario,
/// rate with its 95 % Wilson interval drawn as a bar), the success-against-difficulty figure
/// when given, one results table of every planner x scenario that sorts (click a heading) and
/// filters (a text box) with a small inline script, per scenario a results table and its
/// comparison picture (up to options.max_embedded_scenarios scenarios; beyond, thumbnails in
/// the big table instead), the per-planner totals, and a Table-1-like CPU comparison.
/// Pictures without bytes are linked by `file`; an image that fails to load is marked and
/// says so. Scenarios follow the summary's (sorted) order.
std::string SuiteReportPage(const nlohmann::json& summary, const std::vector<SuitePicture>& pictures,
                            const HtmlOptions& options);

/// Writes the suite page atomically. With options.embed_pictures (and no more scenarios than
/// options.max_embedded_scenarios), a picture given only by `file` is read from the page's
/// folder and embedded (false with the path when unreadable).
bool WriteSuiteReportHtml(const std::string& path, const nlohmann::json& summary,
                          const std::vector<SuitePicture>& pictures, const HtmlOptions& options,
                          std::string* error);

/// The same for the suite command's existing picture list (ReportPicture: scenario and a
/// DIR-relative file), so cmd_suite.cpp needs one changed line.
bool WriteSuiteReportHtml(const std::string& path, const nlohmann::json& summary,
                          const std::vector<ReportPicture>& pictures, const HtmlOptions& options,
                          std::string* error);

/// Text for HTML content and attribute values: & < > " ' replaced by entities.
std::string EscapeHtml(std::string_view text);

/// Text for XML 1.0 content and attribute values (JUnit files): & < > " ' replaced by
/// entities (&apos; for '), the control characters XML 1.0 cannot hold (below 0x20 but tab
/// and newline) dropped.
std::string EscapeXml(std::string_view text);

/// RFC 4648 base64 with the standard alphabet and '=' padding.
std::string Base64Encode(std::span<const unsigned char> bytes);

}  // namespace depbench::report
