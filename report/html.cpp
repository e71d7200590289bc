#include "report/html.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "planners/error.h"
#include "report/atomic_file.h"

namespace depbench::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using planners::Fail;

// Appends pieces one by one: "lit" + std::string chains trip GCC 12's false -Wrestrict.
void Cat(std::string& out, std::initializer_list<std::string_view> parts) {
  for (std::string_view p : parts) out.append(p);
}

// printf-style formatting of one double; the C locale is the only one we run in, so the
// decimal point is always '.'.
std::string Printf(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A metric value as cell text: NaN has no value, +inf is a real result (no path, no
// obstacle) and is shown as such.
std::string Number(double v, const char* format) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "\u221e" : "-\u221e";
  return Printf(format, v);
}

// A summary JSON number; null or absent (no successful run) is a dash.
std::string JsonNumber(const json& v, const char* format) {
  return v.is_number() ? Printf(format, v.get<double>()) : "\u2013";
}

const json& Field(const json& j, const char* key) {
  static const json kNull;
  return j.is_object() && j.contains(key) ? j[key] : kNull;
}

std::string JsonString(const json& j, const char* key) {
  const json& v = Field(j, key);
  return v.is_string() ? v.get<std::string>() : std::string();
}

int JsonInt(const json& j, const char* key) {
  const json& v = Field(j, key);
  return v.is_number() ? v.get<int>() : 0;
}

// The page's look: plain, readable, printable. One block so every page is the same.
constexpr std::string_view kStyle =
    "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;color:#1f2328;max-width:1500px;"
    "margin:1.5em auto;padding:0 1.2em;line-height:1.4}\n"
    "h1{font-size:1.6em;margin-bottom:.2em}h2{font-size:1.25em;margin-top:1.8em;"
    "border-bottom:1px solid #d0d7de;padding-bottom:.2em}h3{font-size:1.08em;margin-top:1.4em}\n"
    "p.meta{color:#57606a;margin-top:0}p.note{color:#57606a;font-size:.92em;max-width:60em}\n"
    "table{border-collapse:collapse;margin:.8em 0;font-size:.92em}\n"
    "th,td{border:1px solid #d0d7de;padding:.25em .6em;vertical-align:top}\n"
    "th{background:#f6f8fa;text-align:left}td.num{text-align:right;"
    "font-variant-numeric:tabular-nums;white-space:nowrap}\n"
    "tr.group th{background:#eaeef2}td.desc{color:#57606a}th code{font-weight:normal}\n"
    "code{font-family:'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:.92em}\n"
    ".success{color:#1a7f37;font-weight:bold}.collision,.error{color:#b42318;font-weight:bold}"
    ".timeout,.stuck{color:#9a6700;font-weight:bold}\n"
    "figure{margin:1em 0}figure img{max-width:100%;height:auto;border:1px solid #d0d7de}\n"
    "figcaption{color:#57606a;font-size:.9em}details{margin:.6em 0}summary{cursor:pointer}\n"
    "figure.series img{max-width:min(100%,1100px)}\n"
    ".ci{position:relative;width:10em;height:.7em;background:#eaeef2;margin-top:.25em}\n"
    ".ci .band{position:absolute;top:0;height:100%;background:#9ecbff}\n"
    ".ci .pt{position:absolute;top:-.15em;width:2px;height:1em;background:#0a3069}\n"
    "td.rate{white-space:nowrap}.small{color:#57606a;font-size:.85em}\n"
    "table.sortable th{cursor:pointer}table.sortable th[data-dir=asc]::after{content:' \\25b2'}"
    "table.sortable th[data-dir=desc]::after{content:' \\25bc'}\n"
    "img.thumb{width:240px;height:auto;border:1px solid #d0d7de}"
    "img.missing{outline:3px solid #b42318}\n";

std::string PageStart(const std::string& title) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  Cat(out, {"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>",
            EscapeHtml(title), "</title>\n<style>\n", kStyle, "</style>\n</head>\n<body>\n"});
  return out;
}

constexpr std::string_view kPageEnd =
    "<p class=\"note\">Written by depbench. docs/report.md explains this page; docs/metrics.md "
    "defines every metric.</p>\n</body>\n</html>\n";

std::string DataUri(const std::vector<unsigned char>& png) {
  return "data:image/png;base64," + Base64Encode(png);
}

std::string Figure(const std::string& src, const std::string& alt, const std::string& caption,
                   std::string_view css_class = {}) {
  std::string out = css_class.empty() ? "<figure>" : "<figure class=\"" + std::string(css_class) + "\">";
  out += "<img src=\"";
  Cat(out, {src, "\" alt=\"", EscapeHtml(alt), "\">"});
  if (!caption.empty()) Cat(out, {"<figcaption>", EscapeHtml(caption), "</figcaption>"});
  return out + "</figure>\n";
}

std::string OutcomeCell(sim::Outcome outcome) {
  const std::string name = sim::ToString(outcome);
  return "<td class=\"" + name + "\">" + name + "</td>";
}

std::string NumCell(const std::string& text) { return "<td class=\"num\">" + EscapeHtml(text) + "</td>"; }

// One row of the metrics table: the run.json key, what it is, its unit, its cell text.
struct MetricRow {
  const char* key;
  const char* what;
  const char* unit;
  std::string (*cell)(const RunMetrics&);
};

const std::vector<MetricRow>& MetricRows() {
  static const std::vector<MetricRow> rows = {
      {"time_s", "simulated time at the end", "s",
       [](const RunMetrics& m) { return Number(m.time_s, "%.2f"); }},
      {"path_length_m", "length of the true path", "m",
       [](const RunMetrics& m) { return Number(m.path_length_m, "%.3f"); }},
      {"shortest_path_m", "shortest collision-free path (\u221e: none)", "m",
       [](const RunMetrics& m) { return Number(m.shortest_path_m, "%.3f"); }},
      {"path_efficiency", "shortest / max(length, shortest)", "",
       [](const RunMetrics& m) { return Number(m.path_efficiency, "%.3f"); }},
      {"spl", "efficiency if successful, else 0", "",
       [](const RunMetrics& m) { return Number(m.spl, "%.3f"); }},
      {"min_clearance_m", "closest approach of the footprint (\u221e: no obstacle)", "m",
       [](const RunMetrics& m) { return Number(m.min_clearance_m, "%.3f"); }},
      {"time_in_danger_pct", "share of time with clearance \u2264 d_safe", "%",
       [](const RunMetrics& m) { return Number(m.time_in_danger_pct, "%.1f"); }},
      {"danger_distance_m", "d_safe", "m",
       [](const RunMetrics& m) { return Number(m.danger_distance_m, "%.3f"); }},
      {"path_smoothness", "\u03a3 \u2016\u0394x\u1d62\u208a\u2081 \u2212 \u0394x\u1d62\u2016\u00b2",
       "m\u00b2", [](const RunMetrics& m) { return Number(m.path_smoothness, "%.4g"); }},
      {"velocity_smoothness", "mean |\u0394v| / \u0394t", "m/s\u00b2",
       [](const RunMetrics& m) { return Number(m.velocity_smoothness, "%.4g"); }},
      {"heading_change_rad", "\u03a3 |\u0394yaw|", "rad",
       [](const RunMetrics& m) { return Number(m.heading_change_rad, "%.3f"); }},
      {"angle_over_length", "heading change / path length", "rad/m",
       [](const RunMetrics& m) { return Number(m.angle_over_length, "%.3f"); }},
      {"max_abs_angular_velocity", "max |\u03c9|", "rad/s",
       [](const RunMetrics& m) { return Number(m.max_abs_angular_velocity, "%.3f"); }},
      {"target_switches", "times the chosen target jumped", "",
       [](const RunMetrics& m) { return std::to_string(m.target_switches); }},
      {"odometry_error_m", "|odometry \u2212 truth| at the end", "m",
       [](const RunMetrics& m) { return Number(m.odometry_error_m, "%.3f"); }},
      {"odometry_heading_error_rad", "|odometry yaw \u2212 true yaw| at the end", "rad",
       [](const RunMetrics& m) { return Number(m.odometry_heading_error_rad, "%.4f"); }},
      {"collisions", "separate contacts", "",
       [](const RunMetrics& m) { return std::to_string(m.collisions); }},
  };
  return rows;
}

// The CPU table's rows, grouped as in the paper's Table 1 (a group heading, then figures).
struct CpuRow {
  const char* group;  // non-null starts a group heading row
  const char* what;
  std::string (*cell)(const CpuMetrics&);
};

const std::vector<CpuRow>& CpuRows() {
  static const std::vector<CpuRow> rows = {
      {"CPU usage of planning, % of the scan period (thread CPU time)", "average",
       [](const CpuMetrics& c) { return Number(c.planner_cpu_percent.mean, "%.3f"); }},
      {nullptr, "median", [](const CpuMetrics& c) { return Number(c.planner_cpu_percent.median, "%.3f"); }},
      {nullptr, "maximum", [](const CpuMetrics& c) { return Number(c.planner_cpu_percent.max, "%.3f"); }},
      {"Planning time per call, \u00b5s (wall clock)", "mean",
       [](const CpuMetrics& c) { return Number(c.planner_us.mean, "%.1f"); }},
      {nullptr, "median", [](const CpuMetrics& c) { return Number(c.planner_us.median, "%.1f"); }},
      {nullptr, "95th percentile", [](const CpuMetrics& c) { return Number(c.planner_us.p95, "%.1f"); }},
      {nullptr, "maximum", [](const CpuMetrics& c) { return Number(c.planner_us.max, "%.1f"); }},
      {"Planning CPU time per call, \u00b5s (thread CPU time)", "median",
       [](const CpuMetrics& c) { return Number(c.planner_cpu_us.median, "%.1f"); }},
      {nullptr, "maximum", [](const CpuMetrics& c) { return Number(c.planner_cpu_us.max, "%.1f"); }},
      {"Memory", "peak resident set of the process, MB",
       [](const CpuMetrics& c) { return Number(c.peak_rss_mb, "%.1f"); }},
      {"Run", "planning calls", [](const CpuMetrics& c) { return std::to_string(c.plan_cycles); }},
      {nullptr, "wall-clock time, s", [](const CpuMetrics& c) { return Number(c.wall_s, "%.3f"); }},
      {nullptr, "real-time factor (simulated s per wall s)",
       [](const CpuMetrics& c) { return Number(c.real_time_factor, "%.1f"); }},
  };
  return rows;
}

constexpr std::string_view kTimingNote =
    "Timing depends on the machine and its load: these figures are measured for information, "
    "are never hashed and never gated, and are not part of the determinism guarantee. "
    "Thread CPU time is read by a system call, and each CPU figure includes that clock's own "
    "cost (about a microsecond on a virtual machine), so for short calls it can exceed the "
    "wall-clock time (docs/metrics.md, \"Planner time\").";

std::string PlannerHeader(const std::vector<const sim::RunRecord*>& runs) {
  std::string out;
  for (const sim::RunRecord* r : runs) Cat(out, {"<th>", EscapeHtml(r->planner), "</th>"});
  return out;
}

std::string RunHeading(const sim::Scenario& scenario, const std::vector<const sim::RunRecord*>& runs,
                       const HtmlOptions& options, std::string* title) {
  std::string planners;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    planners += (i > 0 ? (i + 1 == runs.size() ? " and " : ", ") : "") + runs[i]->planner;
  }
  *title = options.title.empty() ? "depbench: " + scenario.name + ", " + planners : options.title;
  std::string out = "<h1>" + EscapeHtml(*title) + "</h1>\n<p class=\"meta\">Scenario <code>";
  const std::string seed = runs.empty() ? std::to_string(scenario.seed) : std::to_string(runs.front()->seed);
  Cat(out, {EscapeHtml(scenario.name), "</code>, seed ", seed, ", start (",
            Printf("%.2f", scenario.start.x), ", ", Printf("%.2f", scenario.start.y),
            ") m to goal (", Printf("%.2f", scenario.goal.x), ", ",
            Printf("%.2f", scenario.goal.y), ") m, time limit ",
            Printf("%.0f", scenario.limits.time_limit), " s, LiDAR ",
            Printf("%.4g", scenario.lidar.rate_hz), " Hz (the planning period).</p>\n"});
  return out;
}

std::string MetricsTable(const std::vector<const sim::RunRecord*>& runs,
                         const std::vector<RunMetrics>& metrics) {
  std::string out = "<table>\n<tr><th>metric (run.json key)</th><th>what</th><th>unit</th>";
  Cat(out, {PlannerHeader(runs), "</tr>\n<tr><th>outcome</th><td class=\"desc\">how the run ended</td><td></td>"});
  for (const sim::RunRecord* r : runs) out += OutcomeCell(r->outcome);
  out += "</tr>\n<tr><th>message</th><td class=\"desc\">why</td><td></td>";
  for (const sim::RunRecord* r : runs) Cat(out, {"<td>", EscapeHtml(r->message), "</td>"});
  out += "</tr>\n";
  for (const MetricRow& row : MetricRows()) {
    Cat(out, {"<tr><th><code>", row.key, "</code></th><td class=\"desc\">", EscapeHtml(row.what),
              "</td><td>", EscapeHtml(row.unit), "</td>"});
    for (const RunMetrics& m : metrics) out += NumCell(row.cell(m));
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string CpuTable(const std::vector<const sim::RunRecord*>& runs, const std::vector<CpuMetrics>& cpu) {
  std::string out = "<table>\n<tr><th>metric</th>" + PlannerHeader(runs) + "</tr>\n";
  const std::string span = std::to_string(runs.size() + 1);
  for (const CpuRow& row : CpuRows()) {
    if (row.group) Cat(out, {"<tr class=\"group\"><th colspan=\"", span, "\">", EscapeHtml(row.group), "</th></tr>\n"});
    Cat(out, {"<tr><td>", EscapeHtml(row.what), "</td>"});
    for (const CpuMetrics& c : cpu) out += NumCell(row.cell(c));
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string ParamsTable(const std::vector<const sim::RunRecord*>& runs) {
  std::set<std::string> keys;
  for (const sim::RunRecord* r : runs) {
    for (const auto& [k, v] : r->planner_params) keys.insert(k);
  }
  if (keys.empty()) return "<p>No planner parameters.</p>\n";
  std::string out = "<table>\n<tr><th>parameter</th>" + PlannerHeader(runs) + "</tr>\n";
  for (const std::string& k : keys) {
    Cat(out, {"<tr><th><code>", EscapeHtml(k), "</code></th>"});
    for (const sim::RunRecord* r : runs) {
      const auto it = r->planner_params.find(k);
      std::string text = "\u2013";
      if (it != r->planner_params.end()) {
        const double* d = std::get_if<double>(&it->second);
        text = d ? Number(*d, "%.6g") : planners::FormatValue(it->second);
      }
      out += NumCell(text);
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

bool CheckLengths(const std::vector<const sim::RunRecord*>& runs, const std::vector<RunMetrics>& metrics,
                  const std::vector<CpuMetrics>& cpu, std::string* error) {
  if (runs.empty()) return Fail(error, "run report: no runs");
  if (metrics.size() != runs.size() || cpu.size() != runs.size()) {
    return Fail(error, "run report: " + std::to_string(runs.size()) + " runs but " +
                           std::to_string(metrics.size()) + " metrics and " + std::to_string(cpu.size()) +
                           " cpu entries (must be equal)");
  }
  for (const sim::RunRecord* r : runs) {
    if (!r) return Fail(error, "run report: a null run");
  }
  return true;
}

// ---- suite page ----

std::vector<std::string> Labels(const json& list) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  if (!list.is_array()) return out;
  for (const json& g : list) {
    const std::string l = JsonString(g, "planner");
    if (seen.insert(l).second) out.push_back(l);
  }
  return out;
}

std::string LabelText(const json& g) {
  const std::string label = JsonString(g, "planner");
  const std::string name = JsonString(g, "planner_name");
  return name.empty() || name == label ? label : label + " (" + name + ")";
}

// Rate, its Wilson interval, s/n and the interval as a bar on [0, 1].
std::string RateCell(const json& g) {
  const json& lo = Field(g, "wilson_low");
  const json& hi = Field(g, "wilson_high");
  const json& p = Field(g, "success_rate");
  std::string out = "<td class=\"rate\"><b>" + JsonNumber(p, "%.2f") + "</b> <span class=\"small\">[" +
                    JsonNumber(lo, "%.2f") + ", " + JsonNumber(hi, "%.2f") + "] " +
                    std::to_string(JsonInt(g, "successes")) + "/" + std::to_string(JsonInt(g, "n")) +
                    "</span>";
  if (lo.is_number() && hi.is_number() && p.is_number()) {
    const double l = 100.0 * lo.get<double>(), h = 100.0 * hi.get<double>();
    Cat(out, {"<div class=\"ci\" title=\"95% Wilson interval\"><span class=\"band\" style=\"left:",
              Printf("%.1f", l), "%;width:", Printf("%.1f", h - l), "%\"></span><span class=\"pt\" style=\"left:",
              Printf("%.1f", 100.0 * p.get<double>()), "%\"></span></div>"});
  }
  return out + "</td>";
}

std::string MedIqr(const json& g, const char* key, const char* format) {
  const json& q = Field(g, key);
  if (!Field(q, "median").is_number()) return "\u2013";  // no successful run
  return JsonNumber(Field(q, "median"), format) + " (" + JsonNumber(Field(q, "iqr"), format) + ")";
}

constexpr std::string_view kResultHeader =
    "<tr><th>planner</th><th>success rate [95% Wilson] s/n</th><th>collision</th><th>timeout</th>"
    "<th>stuck</th><th>error</th><th>time s</th><th>path length m</th><th>path efficiency</th>"
    "<th>min clearance m</th><th>SPL</th></tr>\n";

std::string ResultRow(const json& g) {
  std::string out = "<tr><th>" + EscapeHtml(LabelText(g)) + "</th>" + RateCell(g);
  for (const char* k : {"collisions", "timeouts", "stuck", "errors"}) out += NumCell(std::to_string(JsonInt(g, k)));
  Cat(out, {NumCell(MedIqr(g, "time_s", "%.1f")), NumCell(MedIqr(g, "path_length_m", "%.2f")),
            NumCell(MedIqr(g, "path_efficiency", "%.3f")), NumCell(MedIqr(g, "min_clearance_m", "%.3f")),
            NumCell(JsonNumber(Field(g, "spl"), "%.3f")), "</tr>\n"});
  return out;
}

struct SuiteCpuRow {
  const char* group;
  const char* what;
  const char* key;  // under the group's "cpu"
  const char* format;
};

// The summary's CPU figures (report/suite_summary.cpp): medians over runs of per-run figures,
// maxima over runs for the maxima.
constexpr SuiteCpuRow kSuiteCpuRows[] = {
    {"CPU usage of planning, % of the scan period (thread CPU time)", "average (median over runs of the run mean)",
     "planner_cpu_percent_mean", "%.3f"},
    {nullptr, "median (median over runs)", "planner_cpu_percent_median", "%.3f"},
    {nullptr, "maximum (over all runs)", "planner_cpu_percent_max", "%.3f"},
    {"Planning time per call, \u00b5s (wall clock)", "median (median over runs)", "planner_us_median", "%.1f"},
    {nullptr, "95th percentile (median over runs)", "planner_us_p95_median", "%.1f"},
    {nullptr, "maximum (over all runs)", "planner_us_max", "%.1f"},
    {nullptr, "CPU time, median (median over runs)", "planner_cpu_us_median", "%.1f"},
    {"Run", "real-time factor (median over runs)", "real_time_factor_median", "%.1f"},
    {nullptr, "wall-clock time of all runs, s", "wall_s_total", "%.1f"},
};

std::string SuiteCpuTable(const json& overall, const std::vector<std::string>& labels) {
  std::string out = "<table>\n<tr><th>metric</th>";
  for (const std::string& l : labels) Cat(out, {"<th>", EscapeHtml(l), "</th>"});
  out += "</tr>\n";
  const std::string span = std::to_string(labels.size() + 1);
  for (const SuiteCpuRow& row : kSuiteCpuRows) {
    if (row.group) Cat(out, {"<tr class=\"group\"><th colspan=\"", span, "\">", EscapeHtml(row.group), "</th></tr>\n"});
    Cat(out, {"<tr><td>", EscapeHtml(row.what), "</td>"});
    for (const std::string& l : labels) {
      const json* hit = nullptr;
      for (const json& g : overall) {
        if (JsonString(g, "planner") == l) hit = &g;
      }
      out += NumCell(hit ? JsonNumber(Field(Field(*hit, "cpu"), row.key), row.format) : "\u2013");
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string SuiteCpuGroupTable(const json& groups) {
  std::string out =
      "<table>\n<tr><th>planner</th><th>scenario</th><th>CPU % average</th><th>CPU % median</th>"
      "<th>CPU % max</th><th>plan \u00b5s median</th><th>plan \u00b5s p95</th><th>plan \u00b5s max</th>"
      "<th>real-time factor</th></tr>\n";
  for (const json& g : groups) {
    const json& c = Field(g, "cpu");
    Cat(out, {"<tr><th>", EscapeHtml(LabelText(g)), "</th><td>", EscapeHtml(JsonString(g, "scenario")), "</td>"});
    for (const auto& [key, format] : {std::pair{"planner_cpu_percent_mean", "%.3f"},
                                      {"planner_cpu_percent_median", "%.3f"},
                                      {"planner_cpu_percent_max", "%.3f"},
                                      {"planner_us_median", "%.1f"},
                                      {"planner_us_p95_median", "%.1f"},
                                      {"planner_us_max", "%.1f"},
                                      {"real_time_factor_median", "%.1f"}}) {
      out += NumCell(JsonNumber(Field(c, key), format));
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace

namespace {

// The five markup characters as entities, the apostrophe as `apostrophe`; with `xml`, the
// control characters XML 1.0 cannot hold are dropped.
std::string EscapeMarkup(std::string_view text, const char* apostrophe, bool xml) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += apostrophe; break;
      default:
        if (xml && static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') break;
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string EscapeHtml(std::string_view text) { return EscapeMarkup(text, "&#39;", false); }

std::string EscapeXml(std::string_view text) { return EscapeMarkup(text, "&apos;", true); }

std::string Base64Encode(std::span<const unsigned char> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const unsigned v = (unsigned{bytes[i]} << 16) | (unsigned{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int shift : {18, 12, 6, 0}) out += kAlphabet[(v >> shift) & 63u];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    unsigned v = unsigned{bytes[i]} << 16;
    if (rest == 2) v |= unsigned{bytes[i + 1]} << 8;
    out += kAlphabet[(v >> 18) & 63u];
    out += kAlphabet[(v >> 12) & 63u];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63u] : '=';
    out += '=';
  }
  return out;
}

bool RenderRunReportPictures(const sim::Scenario& scenario, const std::vector<const sim::RunRecord*>& runs,
                             const PlotOptions& plot, RunReportPictures* pictures, std::string* error) {
  RunReportPictures p;
  if (runs.empty()) return Fail(error, "run report: no runs");
  for (const sim::RunRecord* r : runs) {
    if (!r) return Fail(error, "run report: a null run");
  }
  if (runs.size() > 1 && !RenderComparisonPng(scenario, runs, plot, &p.overview_png, error)) return false;
  for (const sim::RunRecord* r : runs) {
    std::vector<unsigned char> png;
    if (!RenderTrajectoryPng(scenario, *r, plot, &png, error)) return false;
    if (runs.size() == 1) {
      p.overview_png = std::move(png);
    } else {
      p.trajectory_png.push_back(std::move(png));
    }
    if (!RenderTimeSeriesPng(*r, plot, &png, error)) return false;
    p.timeseries_png.push_back(std::move(png));
  }
  *pictures = std::move(p);
  return true;
}

std::string RunReportHtml(const sim::Scenario& scenario, const std::vector<const sim::RunRecord*>& runs,
                          const std::vector<RunMetrics>& metrics, const std::vector<CpuMetrics>& cpu,
                          const RunReportPictures& pictures, const HtmlOptions& options) {
  if (!CheckLengths(runs, metrics, cpu, nullptr)) return std::string();
  std::string title;
  const std::string heading = RunHeading(scenario, runs, options, &title);
  std::string out = PageStart(title) + heading;
  const bool several = runs.size() > 1;
  if (options.pictures && !pictures.overview_png.empty()) {
    out += several ? "<h2>Trajectories</h2>\n" : "<h2>Trajectory</h2>\n";
    out += Figure(DataUri(pictures.overview_png), scenario.name + " trajectories",
                  several ? "The runs side by side at the same scale (cf. the paper's Figs. 8-9); the "
                            "colour key is in docs/plots.md."
                          : "True path, odometry (dashed), footprints, evasion points and targets "
                            "coloured by time (cf. the paper's Figs. 6-7); the colour key is in "
                            "docs/plots.md.");
  }
  out += "<h2>Metrics</h2>\n" + MetricsTable(runs, metrics);
  out += "<p class=\"note\">Deterministic: the same binary, scenario and seed give the same "
         "values. Definitions, units and sources: docs/metrics.md.</p>\n";
  if (options.timing) {
    out += "<h2>Computational performance (cf. the paper's Table 1)</h2>\n" + CpuTable(runs, cpu);
    Cat(out, {"<p class=\"note\">", kTimingNote,
              " CPU usage here is the planner's thread CPU time per call over the planning period "
              "(one LiDAR scan); the paper's Table 1 is the robot program's usage on a Raspberry Pi 5. "
              "Peak resident set is the process's high-water mark, so with several planners in one "
              "command a later column includes the earlier runs.</p>\n"});
  }
  if (options.pictures) {
    bool any = false;
    for (std::size_t i = 0; i < runs.size() && i < pictures.timeseries_png.size(); ++i) {
      if (pictures.timeseries_png[i].empty()) continue;
      if (!any) out += "<h2>Time series</h2>\n";
      any = true;
      Cat(out, {"<h3>", EscapeHtml(runs[i]->planner), "</h3>\n"});
      out += Figure(DataUri(pictures.timeseries_png[i]), runs[i]->planner + " time series",
                    "Linear and angular speed, clearance (with d_safe) and planning time per cycle "
                    "against simulated time.",
                    "series");
    }
    any = false;
    for (std::size_t i = 0; i < runs.size() && i < pictures.trajectory_png.size(); ++i) {
      if (pictures.trajectory_png[i].empty()) continue;
      if (!any) out += "<h2>Each run alone</h2>\n";
      any = true;
      Cat(out, {"<details><summary>", EscapeHtml(runs[i]->planner), ": ",
                sim::ToString(runs[i]->outcome), "</summary>\n"});
      out += Figure(DataUri(pictures.trajectory_png[i]), runs[i]->planner + " trajectory", "");
      out += "</details>\n";
    }
  }
  out += "<h2>Planner parameters</h2>\n" + ParamsTable(runs);
  return out + std::string(kPageEnd);
}

bool WriteRunReportHtml(const std::string& path, const sim::Scenario& scenario,
                        const std::vector<const sim::RunRecord*>& runs, const std::vector<RunMetrics>& metrics,
                        const std::vector<CpuMetrics>& cpu, const RunReportPictures& pictures,
                        const HtmlOptions& options, std::string* error) {
  if (!CheckLengths(runs, metrics, cpu, error)) return false;
  return WriteFileAtomic(path, RunReportHtml(scenario, runs, metrics, cpu, pictures, options), error);
}

bool WriteRunReportHtml(const std::string& path, const sim::Scenario& scenario,
                        const std::vector<const sim::RunRecord*>& runs, const std::vector<RunMetrics>& metrics,
                        const std::vector<CpuMetrics>& cpu, const HtmlOptions& options, std::string* error) {
  if (!CheckLengths(runs, metrics, cpu, error)) return false;
  RunReportPictures pictures;
  if (options.pictures && !RenderRunReportPictures(scenario, runs, options.plot, &pictures, error)) {
    return false;
  }
  return WriteRunReportHtml(path, scenario, runs, metrics, cpu, pictures, options, error);
}

// A number cell that sorts by its value: data-v is the raw number, "" when there is none
// (sorted last whichever way).
std::string SortCell(const json& v, const std::string& text) {
  const std::string raw = v.is_number() ? Printf("%.17g", v.get<double>()) : "";
  return "<td class=\"num\" data-v=\"" + raw + "\">" + EscapeHtml(text) + "</td>";
}

// Sorting (click a heading; again to reverse) and filtering (rows whose text holds the box's
// words, all of them, in any case) of table#groups. No outside library; ES2015 only. A
// number cell sorts by its data-v, other cells by their text.
constexpr std::string_view kTableScript =
    "(function(){\n"
    "var t=document.getElementById('groups');if(!t)return;\n"
    "var body=t.tBodies[0],box=document.getElementById('groups-filter'),"
    "count=document.getElementById('groups-count'),heads=t.tHead.rows[0].cells;\n"
    "function filter(){var words=box.value.toLowerCase().split(/\\s+/).filter(Boolean),shown=0;\n"
    " for(var r of body.rows){var text=r.textContent.toLowerCase();"
    "var ok=words.every(function(w){return text.indexOf(w)>=0;});r.hidden=!ok;if(ok)shown++;}\n"
    " count.textContent=shown+' of '+body.rows.length+' rows';}\n"
    "function key(cell){if(cell.dataset.v===undefined)return cell.textContent;"
    "return cell.dataset.v===''?null:Number(cell.dataset.v);}\n"
    "function compare(a,b){if(a===b)return 0;if(a===null)return 1;if(b===null)return -1;"
    "if(typeof a==='number'&&typeof b==='number')return a-b;return String(a).localeCompare(String(b));}\n"
    "Array.prototype.forEach.call(heads,function(h,i){h.addEventListener('click',function(){\n"
    " var dir=h.dataset.dir==='asc'?'desc':'asc';"
    "Array.prototype.forEach.call(heads,function(x){delete x.dataset.dir;});h.dataset.dir=dir;\n"
    " var rows=Array.prototype.slice.call(body.rows);\n"
    " rows.sort(function(x,y){var a=key(x.cells[i]),b=key(y.cells[i]);"
    "if(a===null||b===null)return compare(a,b);var c=compare(a,b);return dir==='asc'?c:-c;});\n"
    " rows.forEach(function(r){body.appendChild(r);});});});\n"
    "box.addEventListener('input',filter);filter();\n"
    "})();\n";

// An image that says when its file is missing (a linked picture moved away from the page).
std::string LinkedImage(const std::string& src, const std::string& alt, std::string_view css_class) {
  std::string out = "<img src=\"" + EscapeHtml(src) + "\" alt=\"" + EscapeHtml(alt) + "\"";
  if (!css_class.empty()) Cat(out, {" class=\"", css_class, "\" loading=\"lazy\""});
  return out + " onerror=\"this.classList.add('missing');this.title='missing file'\">";
}

// Every planner x scenario in one table that sorts and filters; with `thumbnails`, each row
// links its scenario's picture.
std::string GroupsTable(const json& groups, const std::map<std::string, const SuitePicture*>& pictures,
                        bool thumbnails) {
  std::string out =
      "<p><label>Filter: <input id=\"groups-filter\" type=\"search\" placeholder=\"e.g. dep "
      "barn_01\"></label> <span id=\"groups-count\" class=\"small\"></span> <span "
      "class=\"small\">Click a heading to sort.</span></p>\n<table id=\"groups\" "
      "class=\"sortable\">\n<thead><tr><th>planner</th><th>scenario</th><th>n</th><th>success "
      "rate</th><th>Wilson low</th><th>Wilson high</th><th>collision</th><th>timeout</th>"
      "<th>stuck</th><th>error</th><th>time s</th><th>path length m</th><th>path efficiency</th>"
      "<th>min clearance m</th><th>SPL</th>";
  if (thumbnails) out += "<th>picture</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const json& g : groups) {
    const std::string scenario = JsonString(g, "scenario");
    Cat(out, {"<tr><td>", EscapeHtml(LabelText(g)), "</td><td>", EscapeHtml(scenario), "</td>"});
    out += SortCell(Field(g, "n"), std::to_string(JsonInt(g, "n")));
    out += SortCell(Field(g, "success_rate"), JsonNumber(Field(g, "success_rate"), "%.2f"));
    out += SortCell(Field(g, "wilson_low"), JsonNumber(Field(g, "wilson_low"), "%.2f"));
    out += SortCell(Field(g, "wilson_high"), JsonNumber(Field(g, "wilson_high"), "%.2f"));
    for (const char* k : {"collisions", "timeouts", "stuck", "errors"}) {
      out += SortCell(Field(g, k), std::to_string(JsonInt(g, k)));
    }
    for (const auto& [key, format] : {std::pair{"time_s", "%.1f"}, {"path_length_m", "%.2f"},
                                      {"path_efficiency", "%.3f"}, {"min_clearance_m", "%.3f"}}) {
      out += SortCell(Field(Field(g, key), "median"), MedIqr(g, key, format));
    }
    out += SortCell(Field(g, "spl"), JsonNumber(Field(g, "spl"), "%.3f"));
    if (thumbnails) {
      const auto it = pictures.find(scenario);
      out += "<td>";
      if (it != pictures.end() && !it->second->file.empty()) {
        const SuitePicture& p = *it->second;
        Cat(out, {"<a href=\"", EscapeHtml(p.file), "\">",
                  LinkedImage(p.thumbnail.empty() ? p.file : p.thumbnail, scenario + " comparison", "thumb"),
                  "</a>"});
      }
      out += "</td>";
    }
    out += "</tr>\n";
  }
  Cat(out, {"</tbody>\n</table>\n<script>\n", kTableScript, "</script>\n"});
  return out;
}

std::string SuiteReportPage(const json& summary, const std::vector<SuitePicture>& pictures,
                            const HtmlOptions& options) {
  const json& groups = Field(summary, "groups");
  const json& overall = Field(summary, "overall");
  const json empty = json::array();
  const json& group_list = groups.is_array() ? groups : empty;
  const json& overall_list = overall.is_array() ? overall : empty;
  const std::string name = JsonString(summary, "suite");
  const std::string title = options.title.empty() ? "depbench suite " + name : options.title;
  std::string out = PageStart(title);
  const int runs = JsonInt(summary, "runs");
  Cat(out, {"<h1>", EscapeHtml(title), "</h1>\n<p class=\"meta\">", std::to_string(runs),
            " runs. Success rate with its 95 % Wilson score interval (the bar: the interval "
            "shaded, the rate as a tick); time, path length, efficiency and clearance are median "
            "(IQR) over successful runs; SPL is the mean over all runs (a failure counts 0). "
            "Files beside this page: summary.json, summary.md, summary.csv, runs/.</p>\n"});

  // Scenario order of the summary (sorted there); labels in first-seen order.
  std::vector<std::string> scenarios;
  std::set<std::string> seen;
  for (const json& g : group_list) {
    const std::string s = JsonString(g, "scenario");
    if (seen.insert(s).second) scenarios.push_back(s);
  }
  std::vector<std::string> labels = Labels(group_list);
  std::map<std::pair<std::string, std::string>, const json*> cell;
  for (const json& g : group_list) cell[{JsonString(g, "scenario"), JsonString(g, "planner")}] = &g;
  // Many scenarios: pictures linked as thumbnails in the one table, no section per scenario.
  const bool many = static_cast<int>(scenarios.size()) > options.max_embedded_scenarios;
  std::map<std::string, const SuitePicture*> by_scenario;
  const SuitePicture* difficulty = nullptr;
  if (options.pictures) {
    for (const SuitePicture& p : pictures) {
      if (p.difficulty) {
        difficulty = &p;
      } else {
        by_scenario.emplace(p.scenario, &p);
      }
    }
  }

  out += "<h2>Success rate</h2>\n<table>\n<tr><th>scenario</th>";
  for (const std::string& l : labels) Cat(out, {"<th>", EscapeHtml(l), "</th>"});
  out += "</tr>\n";
  // Anchors by position: scenario names are free text, ids must be unique and plain.
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string& s = scenarios[i];
    if (many) {
      // No section to jump to: the name links the scenario's picture, when there is one.
      const auto it = by_scenario.find(s);
      const bool linked = it != by_scenario.end() && !it->second->file.empty();
      out += linked ? "<tr><th><a href=\"" + EscapeHtml(it->second->file) + "\">" + EscapeHtml(s) + "</a></th>"
                    : "<tr><th>" + EscapeHtml(s) + "</th>";
    } else {
      Cat(out, {"<tr><th><a href=\"#scenario-", std::to_string(i), "\">", EscapeHtml(s), "</a></th>"});
    }
    for (const std::string& l : labels) {
      const auto it = cell.find({s, l});
      out += it == cell.end() ? "<td>\u2013</td>" : RateCell(*it->second);
    }
    out += "</tr>\n";
  }
  if (!overall_list.empty()) {
    out += "<tr><th>all scenarios</th>";
    for (const std::string& l : labels) {
      const json* hit = nullptr;
      for (const json& g : overall_list) {
        if (JsonString(g, "planner") == l) hit = &g;
      }
      out += hit ? RateCell(*hit) : "<td>\u2013</td>";
    }
    out += "</tr>\n";
  }
  out += "</table>\n";

  if (difficulty) {
    out += "<h2>Success against difficulty</h2>\n";
    const std::string caption =
        "Success rate per planner in bins of the suite's worlds ordered by difficulty index "
        "(docs/suites.md), with 95 % Wilson intervals.";
    if (!difficulty->png.empty() && !many) {
      out += Figure(DataUri(difficulty->png), "success against difficulty", caption);
    } else if (!difficulty->file.empty()) {
      Cat(out, {"<figure><a href=\"", EscapeHtml(difficulty->file), "\">",
                LinkedImage(difficulty->file, "success against difficulty", ""), "</a><figcaption>",
                EscapeHtml(caption), "</figcaption></figure>\n"});
    }
  }

  out += "<h2>Every planner and scenario</h2>\n<p class=\"note\">Time, path length, efficiency "
         "and clearance: median (IQR) over successful runs, \u2013 when none succeeded; sorted by "
         "the median.</p>\n";
  out += GroupsTable(group_list, by_scenario, many);

  if (!many) {
    out += "<h2>Per scenario</h2>\n<p class=\"note\">Time, path length, efficiency and clearance: "
           "median (IQR) over successful runs, \u2013 when none succeeded.</p>\n";
  }
  for (std::size_t i = 0; i < scenarios.size() && !many; ++i) {
    const std::string& s = scenarios[i];
    Cat(out, {"<h3 id=\"scenario-", std::to_string(i), "\">", EscapeHtml(s), "</h3>\n<table>\n",
              kResultHeader});
    for (const json& g : group_list) {
      if (JsonString(g, "scenario") == s) out += ResultRow(g);
    }
    out += "</table>\n";
    if (!options.pictures) continue;
    for (const SuitePicture& p : pictures) {
      if (p.difficulty || p.scenario != s) continue;
      const std::string caption = "Trial 0 of each planner on " + s + ", side by side at the same scale.";
      if (!p.png.empty()) {
        out += Figure(DataUri(p.png), s + " comparison", caption);
      } else if (!p.file.empty()) {
        Cat(out, {"<figure><a href=\"", EscapeHtml(p.file), "\">",
                  LinkedImage(p.file, s + " comparison", ""), "</a><figcaption>",
                  EscapeHtml(caption), "</figcaption></figure>\n"});
      }
    }
  }
  if (!overall_list.empty()) {
    Cat(out, {"<h2>All scenarios</h2>\n<table>\n", kResultHeader});
    for (const json& g : overall_list) out += ResultRow(g);
    out += "</table>\n";
  }
  if (options.timing) {
    out += "<h2>Computational performance (cf. the paper's Table 1)</h2>\n";
    if (!overall_list.empty()) out += SuiteCpuTable(overall_list, Labels(overall_list));
    out += "<h3>Per planner and scenario</h3>\n" + SuiteCpuGroupTable(group_list);
    Cat(out, {"<p class=\"note\">", kTimingNote,
              " The suite runs several runs at once, so per-call times include contention between "
              "threads; compare planners measured in the same suite only.</p>\n"});
  }
  return out + std::string(kPageEnd);
}

bool WriteSuiteReportHtml(const std::string& path, const json& summary, const std::vector<SuitePicture>& pictures,
                          const HtmlOptions& options, std::string* error) {
  std::vector<SuitePicture> resolved = pictures;
  std::set<std::string> scenarios;
  for (const json& g : Field(summary, "groups").is_array() ? summary["groups"] : json::array()) {
    scenarios.insert(JsonString(g, "scenario"));
  }
  const bool many = static_cast<int>(scenarios.size()) > options.max_embedded_scenarios;
  if (options.pictures && options.embed_pictures && !many) {
    const fs::path dir = fs::path(path).parent_path();
    for (SuitePicture& p : resolved) {
      if (!p.png.empty() || p.file.empty()) continue;
      std::string bytes;
      if (!ReadFile((dir / p.file).string(), &bytes, error)) return false;
      p.png.assign(bytes.begin(), bytes.end());
    }
  }
  return WriteFileAtomic(path, SuiteReportPage(summary, resolved, options), error);
}

bool WriteSuiteReportHtml(const std::string& path, const json& summary, const std::vector<ReportPicture>& pictures,
                          const HtmlOptions& options, std::string* error) {
  std::vector<SuitePicture> converted;
  for (const ReportPicture& p : pictures) {
    converted.push_back({p.scenario, {}, p.file, p.thumbnail, p.difficulty});
  }
  return WriteSuiteReportHtml(path, summary, converted, options, error);
}

}  // namespace depbench::report
