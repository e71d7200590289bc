// The HTML reports: structure (balanced tags), content (each value passed in appears),
// escaping, embedded pictures that decode, and byte-identical output for identical input.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "report/atomic_file.h"
#include "report/html.h"
#include "tests/common/straight_run.h"

namespace depbench::report {
namespace {

namespace fs = std::filesystem;
using planners::Vec2;

// ---- a small checker: tags balanced, attributes quoted, no stray '<' ----

bool IsVoid(const std::string& tag) {
  for (const char* v : {"meta", "img", "br", "hr", "link", "input", "col", "wbr", "source"}) {
    if (tag == v) return true;
  }
  return false;
}

// Returns "" when every opened non-void element is closed in order, else what went wrong.
std::string CheckBalanced(const std::string& html) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = html.find('<', i)) != std::string::npos) {
    if (html.compare(i, 9, "<!DOCTYPE") == 0) {
      i = html.find('>', i);
      continue;
    }
    const std::size_t end = html.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    std::string inner = html.substr(i + 1, end - i - 1);
    // Quotes must pair up inside a tag, so a '>' inside an attribute cannot fool us.
    if (std::count(inner.begin(), inner.end(), '"') % 2 != 0) return "odd quotes in <" + inner + ">";
    const bool closing = !inner.empty() && inner[0] == '/';
    std::size_t k = closing ? 1 : 0;
    std::string name;
    while (k < inner.size() && (std::isalnum(static_cast<unsigned char>(inner[k])) != 0)) name += inner[k++];
    if (name.empty()) return "stray '<' at " + std::to_string(i);
    if (closing) {
      if (stack.empty() || stack.back() != name) {
        return "</" + name + "> closes " + (stack.empty() ? std::string("nothing") : "<" + stack.back() + ">");
      }
      stack.pop_back();
    } else if (!IsVoid(name)) {
      stack.push_back(name);
    }
    // <style> holds CSS and <script> code, not markup: skip to the end.
    if (!closing && (name == "style" || name == "script")) {
      const std::size_t close = html.find("</" + name + ">", end);
      if (close == std::string::npos) return "unclosed <" + name + ">";
      i = close;
      continue;
    }
    i = end + 1;
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return "";
}

TEST(HtmlChecker, CatchesUnbalancedTags) {
  EXPECT_EQ(CheckBalanced("<p><b>x</b></p>"), "");
  EXPECT_NE(CheckBalanced("<p><b>x</p></b>"), "");
  EXPECT_NE(CheckBalanced("<table><tr><td>1</td></table>"), "");
  EXPECT_NE(CheckBalanced("<p>a < b</p>"), "");
  EXPECT_EQ(CheckBalanced("<p><img src=\"x\" alt=\"y\"></p>"), "");
}

// ---- base64 ----

std::vector<unsigned char> Base64Decode(const std::string& text, bool* ok) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  *ok = text.size() % 4 == 0;
  unsigned v = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    const std::size_t d = kAlphabet.find(c);
    if (d == std::string::npos) {
      *ok = false;
      return out;
    }
    v = (v << 6) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((v >> bits) & 0xFFu));
    }
  }
  return out;
}

std::string B64(const std::string& s) {
  return Base64Encode(std::span(reinterpret_cast<const unsigned char*>(s.data()), s.size()));
}

TEST(Base64, Rfc4648TestVectors) {
  // RFC 4648 section 10.
  EXPECT_EQ(B64(""), "");
  EXPECT_EQ(B64("f"), "Zg==");
  EXPECT_EQ(B64("fo"), "Zm8=");
  EXPECT_EQ(B64("foo"), "Zm9v");
  EXPECT_EQ(B64("foob"), "Zm9vYg==");
  EXPECT_EQ(B64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(B64("foobar"), "Zm9vYmFy");
  // High bytes: 0xFF 0xFE 0xFD = 111111 111111 111011 111101 -> "//79".
  const std::vector<unsigned char> high = {0xFF, 0xFE, 0xFD};
  EXPECT_EQ(Base64Encode(high), "//79");
}

TEST(Base64, RoundTripsEveryByte) {
  std::vector<unsigned char> all(256);
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<unsigned char>(i);
  bool ok = false;
  EXPECT_EQ(Base64Decode(Base64Encode(all), &ok), all);
  EXPECT_TRUE(ok);
}

TEST(EscapeHtml, ReplacesTheFiveSpecialCharacters) {
  EXPECT_EQ(EscapeHtml("a<b & c>\"d\" 'e'"), "a&lt;b &amp; c&gt;&quot;d&quot; &#39;e&#39;");
  EXPECT_EQ(EscapeHtml("plain"), "plain");
}

TEST(EscapeXml, ReplacesTheFiveAndDropsWhatXmlCannotHold) {
  EXPECT_EQ(EscapeXml("a<b & c>\"d\" 'e'"), "a&lt;b &amp; c&gt;&quot;d&quot; &apos;e&apos;");
  // Tab and newline stay; other control characters have no place in XML 1.0.
  EXPECT_EQ(EscapeXml("x\ty\nz\x01\x1f!"), "x\ty\nz!");
}

// ---- the run page ----

// A 10 x 5 m room with one box; the robot drives straight along y from x = 1 to x = 9.
sim::Scenario Room(const std::string& name) {
  sim::Scenario s = test::BoxRoom(name, Vec2(10.0, 5.0), Vec2(5.0, 4.2));
  s.seed = 7;
  return s;
}

sim::RunRecord Straight(double y, const std::string& planner, sim::Outcome outcome) {
  sim::RunRecord r = test::StraightRun("room", planner, y, 0.1, 320);  // 10 Hz for 32 s
  r.seed = 7;
  r.outcome = outcome;
  r.message = "ended <here> & now";
  r.planner_params = {{"w_angle", 0.5}, {"eps", 0.35}};
  for (int i = 0; i < 20; ++i) {
    sim::PlanCycle c;
    c.t = i * 1.6;
    c.odom = r.trajectory[static_cast<std::size_t>(i) * 16].truth;
    c.wall_us = 10.0 + i;
    c.cpu_us = 9.0 + i;
    r.cycles.push_back(c);
  }
  return r;
}

// Distinctive values, so each can be found in the page exactly as formatted.
RunMetrics MetricsA() {
  RunMetrics m;
  m.time_s = 31.25;                // "31.25"
  m.path_length_m = 8.125;         // "%.3f" -> "8.125"
  m.collisions = 0;
  m.shortest_path_m = 7.875;       // "7.875"
  m.path_efficiency = 7.875 / 8.125;  // 0.96923... -> "0.969"
  m.spl = 7.875 / 8.125;
  m.min_clearance_m = 0.4375;      // "%.3f" -> "0.438" (round half to even on the binary value 0.4375 exactly: glibc gives 0.438)
  m.time_in_danger_pct = 12.5;     // "12.5"
  m.danger_distance_m = 0.1;
  m.path_smoothness = 0.0123;      // "%.4g" -> "0.0123"
  m.velocity_smoothness = 0.0456;  // "0.0456"
  m.heading_change_rad = 1.234;
  m.angle_over_length = 0.152;
  m.max_abs_angular_velocity = 0.777;
  m.target_switches = 17;
  m.odometry_error_m = 0.321;
  m.odometry_heading_error_rad = 0.0123;
  return m;
}

RunMetrics MetricsB() {
  RunMetrics m = MetricsA();
  m.time_s = 44.75;
  m.collisions = 3;
  m.shortest_path_m = std::numeric_limits<double>::infinity();  // no path: shown as infinity
  m.path_efficiency = 0.0;
  m.spl = 0.0;
  m.target_switches = 29;
  return m;
}

CpuMetrics Cpu(double scale) {
  CpuMetrics c;
  c.planner_us = {11.5 * scale, 10.5 * scale, 25.5 * scale, 99.5 * scale};
  c.planner_cpu_us = {10.0 * scale, 9.5 * scale, 20.0 * scale, 80.0 * scale};
  c.planner_cpu_percent = {0.625 * scale, 0.5 * scale, 0.0, 4.25 * scale};
  c.plan_cycles = 20;
  c.peak_rss_mb = 111.0 * scale;
  c.wall_s = 0.5 * scale;
  c.real_time_factor = 64.0 / scale;
  return c;
}

std::string FirstDataUriPayload(const std::string& html) {
  const std::string prefix = "data:image/png;base64,";
  const std::size_t a = html.find(prefix);
  if (a == std::string::npos) return "";
  const std::size_t b = html.find('"', a);
  return html.substr(a + prefix.size(), b - a - prefix.size());
}

std::size_t Count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t i = haystack.find(needle); i != std::string::npos; i = haystack.find(needle, i + 1)) ++n;
  return n;
}

class RunPage : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario = Room("room <A&B>");
    a = Straight(2.5, "dep", sim::Outcome::kSuccess);
    b = Straight(1.5, "vph<&>", sim::Outcome::kCollision);
    runs = {&a, &b};
    metrics = {MetricsA(), MetricsB()};
    cpu = {Cpu(1.0), Cpu(2.0)};
    options.plot.width_px = 800;  // the smallest allowed: quick to draw
    options.plot.supersample = 1;
  }
  sim::Scenario scenario;
  sim::RunRecord a, b;
  std::vector<const sim::RunRecord*> runs;
  std::vector<RunMetrics> metrics;
  std::vector<CpuMetrics> cpu;
  HtmlOptions options;
};

TEST_F(RunPage, TablesOnlyPageIsBalancedAndHoldsEveryValue) {
  options.pictures = false;
  const std::string html = RunReportHtml(scenario, runs, metrics, cpu, RunReportPictures{}, options);
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(CheckBalanced(html), "");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("data:image"), std::string::npos);
  // Outcomes, with their class for the colour.
  EXPECT_NE(html.find("<td class=\"success\">success</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"collision\">collision</td>"), std::string::npos);
  // Metric values as formatted: a number cell each.
  for (const char* v : {"31.25", "44.75", "8.125", "7.875", "0.969", "0.438", "12.5", "0.0123",
                        "0.0456", "1.234", "0.152", "0.777", "17", "29", "0.321", "3"}) {
    EXPECT_NE(html.find(std::string("<td class=\"num\">") + v + "</td>"), std::string::npos) << v;
  }
  EXPECT_NE(html.find("<td class=\"num\">\u221e</td>"), std::string::npos);  // B's shortest path
  // Table 1 figures: CPU % mean 0.625 and 1.250, median 0.500 and 1.000, max 4.250 and 8.500;
  // planning us median 10.5 and 21.0, p95 25.5 and 51.0, max 99.5 and 199.0; memory 111.0, 222.0.
  for (const char* v : {"0.625", "1.250", "0.500", "1.000", "4.250", "8.500", "10.5", "21.0",
                        "25.5", "51.0", "99.5", "199.0", "111.0", "222.0"}) {
    EXPECT_NE(html.find(std::string("<td class=\"num\">") + v + "</td>"), std::string::npos) << v;
  }
  EXPECT_NE(html.find("not part of the determinism guarantee"), std::string::npos);
  // Parameters of both runs: eps 0.35, w_angle 0.5 (%.6g).
  EXPECT_EQ(Count(html, "<td class=\"num\">0.35</td>"), 2u);
  EXPECT_NE(html.find("<code>w_angle</code>"), std::string::npos);
}

TEST_F(RunPage, EscapesNamesAndMessages) {
  options.pictures = false;
  const std::string html = RunReportHtml(scenario, runs, metrics, cpu, RunReportPictures{}, options);
  EXPECT_EQ(html.find("<A&B>"), std::string::npos);
  EXPECT_EQ(html.find("vph<&>"), std::string::npos);
  EXPECT_EQ(html.find("<here>"), std::string::npos);
  EXPECT_NE(html.find("room &lt;A&amp;B&gt;"), std::string::npos);
  EXPECT_NE(html.find("<th>vph&lt;&amp;&gt;</th>"), std::string::npos);
  EXPECT_NE(html.find("ended &lt;here&gt; &amp; now"), std::string::npos);
  EXPECT_EQ(CheckBalanced(html), "");
}

TEST_F(RunPage, EmbedsDecodablePngsAndIsDeterministic) {
  const fs::path dir = fs::path(::testing::TempDir()) / "html_run_page";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "report.html").string();
  std::string error;
  ASSERT_TRUE(WriteRunReportHtml(path, scenario, runs, metrics, cpu, options, &error)) << error;
  std::string html;
  ASSERT_TRUE(ReadFile(path, &html, &error)) << error;
  EXPECT_EQ(CheckBalanced(html), "");
  // Two runs: the comparison, two time series and two single trajectories.
  EXPECT_EQ(Count(html, "data:image/png;base64,"), 5u);
  bool ok = false;
  const std::vector<unsigned char> png = Base64Decode(FirstDataUriPayload(html), &ok);
  ASSERT_TRUE(ok);
  ASSERT_GT(png.size(), 8u);
  const std::vector<unsigned char> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin()));
  // The embedded overview is exactly the comparison picture.
  std::vector<unsigned char> comparison;
  ASSERT_TRUE(RenderComparisonPng(scenario, runs, options.plot, &comparison, &error)) << error;
  EXPECT_EQ(png, comparison);

  const std::string again_path = (dir / "again.html").string();
  ASSERT_TRUE(WriteRunReportHtml(again_path, scenario, runs, metrics, cpu, options, &error)) << error;
  std::string again;
  ASSERT_TRUE(ReadFile(again_path, &again, &error));
  EXPECT_EQ(html, again);
  if (const char* keep = std::getenv("DEPBENCH_HTML_SAMPLES")) {
    fs::copy_file(path, fs::path(keep) / "run_report.html", fs::copy_options::overwrite_existing);
  }
}

TEST_F(RunPage, WithoutTimingThePageIgnoresCpuFigures) {
  options.pictures = false;
  options.timing = false;
  const std::string one = RunReportHtml(scenario, runs, metrics, cpu, RunReportPictures{}, options);
  cpu = {Cpu(3.0), Cpu(5.0)};
  EXPECT_EQ(one, RunReportHtml(scenario, runs, metrics, cpu, RunReportPictures{}, options));
  EXPECT_EQ(one.find("Table 1"), std::string::npos);
  EXPECT_NE(one.find("<code>path_length_m</code>"), std::string::npos);
  options.timing = true;
  EXPECT_NE(one, RunReportHtml(scenario, runs, metrics, cpu, RunReportPictures{}, options));
}

TEST_F(RunPage, OneRunShowsItsTrajectoryOnce) {
  runs = {&a};
  metrics = {MetricsA()};
  cpu = {Cpu(1.0)};
  RunReportPictures pictures;
  std::string error;
  ASSERT_TRUE(RenderRunReportPictures(scenario, runs, options.plot, &pictures, &error)) << error;
  std::vector<unsigned char> trajectory;
  ASSERT_TRUE(RenderTrajectoryPng(scenario, a, options.plot, &trajectory, &error)) << error;
  EXPECT_EQ(pictures.overview_png, trajectory);
  EXPECT_TRUE(pictures.trajectory_png.empty());
  ASSERT_EQ(pictures.timeseries_png.size(), 1u);
  const std::string html = RunReportHtml(scenario, runs, metrics, cpu, pictures, options);
  EXPECT_EQ(Count(html, "data:image/png;base64,"), 2u);  // trajectory + time series
  EXPECT_EQ(html.find("<details>"), std::string::npos);
  EXPECT_EQ(CheckBalanced(html), "");
}

TEST_F(RunPage, MismatchedInputsAreRefused) {
  metrics.pop_back();
  std::string error;
  EXPECT_FALSE(WriteRunReportHtml((fs::path(::testing::TempDir()) / "never.html").string(), scenario,
                                  runs, metrics, cpu, RunReportPictures{}, options, &error));
  EXPECT_NE(error.find("2 runs but 1 metrics"), std::string::npos) << error;
  EXPECT_TRUE(RunReportHtml(scenario, runs, metrics, cpu, RunReportPictures{}, options).empty());
  EXPECT_FALSE(fs::exists(fs::path(::testing::TempDir()) / "never.html"));
}

// ---- the suite page ----

nlohmann::json Group(const std::string& planner, const std::string& scenario, int n, int s,
                     double low, double high) {
  nlohmann::json g;
  g["planner"] = planner;
  g["planner_name"] = "dep";
  g["scenario"] = scenario;
  g["n"] = n;
  g["successes"] = s;
  g["success_rate"] = static_cast<double>(s) / n;
  g["wilson_low"] = low;
  g["wilson_high"] = high;
  g["collisions"] = n - s;
  g["timeouts"] = 0;
  g["stuck"] = 0;
  g["errors"] = 0;
  const auto q = [](double median, double iqr) {
    return nlohmann::json{{"n", 1}, {"median", median}, {"q1", median}, {"q3", median + iqr}, {"iqr", iqr}};
  };
  g["time_s"] = q(52.5, 3.25);
  g["path_length_m"] = q(11.75, 0.5);
  g["path_efficiency"] = q(0.875, 0.0625);
  g["min_clearance_m"] = q(0.1875, 0.03125);
  g["spl"] = 0.6875;
  g["cpu"] = {{"planner_us_median", 12.5},       {"planner_us_p95_median", 33.5},
              {"planner_us_max", 404.5},         {"planner_cpu_us_median", 11.5},
              {"planner_cpu_percent_mean", 0.875}, {"planner_cpu_percent_median", 0.625},
              {"planner_cpu_percent_max", 9.125}, {"real_time_factor_median", 77.5},
              {"wall_s_total", 3.5}};
  return g;
}

nlohmann::json Summary() {
  nlohmann::json s;
  s["suite"] = "ci <&>";
  s["runs"] = 40;
  // Wilson 95 % for 17/20: p = 0.85, z^2 = 3.8415, centre (0.85 + 0.09604) / 1.19207 = 0.79362,
  // half 1.95996 / 1.19207 * sqrt(0.006375 + 0.002401) = 0.15398 -> [0.640, 0.948].
  s["groups"] = nlohmann::json::array({Group("dep", "u_shape", 20, 17, 0.6396, 0.9476),
                                       Group("dep_w0", "u_shape", 20, 10, 0.2993, 0.7007)});
  s["groups"][1]["time_s"]["median"] = nullptr;  // as SummarizeRuns writes "no value"
  s["overall"] = nlohmann::json::array({Group("dep", "ALL", 20, 17, 0.6396, 0.9476),
                                        Group("dep_w0", "ALL", 20, 10, 0.2993, 0.7007)});
  return s;
}

TEST(SuitePage, RatesIntervalsMediansAndCpu) {
  const std::vector<unsigned char> fake_png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0};
  const std::string html = SuiteReportPage(Summary(), {{"u_shape", fake_png, ""}}, HtmlOptions{});
  EXPECT_EQ(CheckBalanced(html), "");
  EXPECT_EQ(html.find("ci <&>"), std::string::npos);
  EXPECT_NE(html.find("depbench suite ci &lt;&amp;&gt;"), std::string::npos);
  // Rate 0.85 with [0.64, 0.95] and 17/20; 0.50 with [0.30, 0.70].
  EXPECT_NE(html.find("<b>0.85</b> <span class=\"small\">[0.64, 0.95] 17/20</span>"), std::string::npos);
  EXPECT_NE(html.find("<b>0.50</b> <span class=\"small\">[0.30, 0.70] 10/20</span>"), std::string::npos);
  // The bar: band from 63.96 % (printed 64.0) over 94.76 - 63.96 = 30.80 %, tick at 85.0 %.
  EXPECT_NE(html.find("left:64.0%;width:30.8%"), std::string::npos);
  EXPECT_NE(html.find("class=\"pt\" style=\"left:85.0%\""), std::string::npos);
  // Label with its registry name when they differ.
  EXPECT_NE(html.find("<th>dep_w0 (dep)</th>"), std::string::npos);
  // Medians (IQR), a missing median as a dash, SPL, CPU figures.
  EXPECT_NE(html.find("52.5 (3.2)"), std::string::npos);  // %.1f of 3.25 -> 3.2 (binary 3.25, round-half-even)
  EXPECT_EQ(html.find("\u2013 (3.2)"), std::string::npos);  // no median: a dash alone
  EXPECT_NE(html.find("<td class=\"num\">\u2013</td>"), std::string::npos);
  // The matrix links to the scenario's section.
  EXPECT_NE(html.find("<a href=\"#scenario-0\">u_shape</a>"), std::string::npos);
  EXPECT_NE(html.find("<h3 id=\"scenario-0\">u_shape</h3>"), std::string::npos);
  EXPECT_NE(html.find("11.75 (0.50)"), std::string::npos);
  EXPECT_NE(html.find("0.875 (0.062)"), std::string::npos);
  EXPECT_NE(html.find("0.188 (0.031)"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"num\">0.688</td>"), std::string::npos);
  for (const char* v : {"0.875", "0.625", "9.125", "12.5", "33.5", "404.5", "11.5", "77.5", "3.5"}) {
    EXPECT_NE(html.find(std::string("<td class=\"num\">") + v + "</td>"), std::string::npos) << v;
  }
  EXPECT_NE(html.find("not part of the determinism guarantee"), std::string::npos);
  // One picture, embedded.
  EXPECT_EQ(Count(html, "data:image/png;base64,"), 1u);
  bool ok = false;
  EXPECT_EQ(Base64Decode(FirstDataUriPayload(html), &ok), fake_png);
  EXPECT_EQ(html, SuiteReportPage(Summary(), {{"u_shape", fake_png, ""}}, HtmlOptions{}));
  HtmlOptions no_timing;
  no_timing.timing = false;
  const std::string plain = SuiteReportPage(Summary(), {}, no_timing);
  EXPECT_EQ(plain.find("404.5"), std::string::npos);  // planner_us_max
  EXPECT_EQ(plain.find("data:image"), std::string::npos);
  EXPECT_NE(plain.find("17/20"), std::string::npos);
  EXPECT_EQ(CheckBalanced(plain), "");
}

TEST(SuitePage, LinksOrEmbedsPicturesGivenByFile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "html_suite_page";
  fs::remove_all(dir);
  fs::create_directories(dir / "pictures");
  const std::vector<unsigned char> fake_png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 7};
  std::string error;
  ASSERT_TRUE(WritePngFile((dir / "pictures" / "u_shape.png").string(), fake_png, &error)) << error;
  const std::vector<ReportPicture> pictures = {{"u_shape", "pictures/u_shape.png"}};

  const std::string embedded = (dir / "report.html").string();
  ASSERT_TRUE(WriteSuiteReportHtml(embedded, Summary(), pictures, HtmlOptions{}, &error)) << error;
  std::string html;
  ASSERT_TRUE(ReadFile(embedded, &html, &error));
  bool ok = false;
  EXPECT_EQ(Base64Decode(FirstDataUriPayload(html), &ok), fake_png);
  EXPECT_EQ(CheckBalanced(html), "");

  HtmlOptions linked;
  linked.embed_pictures = false;
  const std::string linked_path = (dir / "linked.html").string();
  ASSERT_TRUE(WriteSuiteReportHtml(linked_path, Summary(), pictures, linked, &error)) << error;
  ASSERT_TRUE(ReadFile(linked_path, &html, &error));
  EXPECT_EQ(html.find("data:image"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"pictures/u_shape.png\""), std::string::npos);
  EXPECT_EQ(CheckBalanced(html), "");

  const std::vector<ReportPicture> missing = {{"u_shape", "pictures/none.png"}};
  EXPECT_FALSE(WriteSuiteReportHtml(embedded, Summary(), missing, HtmlOptions{}, &error));
  EXPECT_NE(error.find("none.png"), std::string::npos) << error;
}

TEST(SuitePage, ManyScenariosLinkThumbnailsInOneSortableTable) {
  // 300 scenarios x 3 labels, every scenario with a 110 KB picture on disk: past
  // max_embedded_scenarios nothing is read or embedded, each row links its thumbnail.
  nlohmann::json s = Summary();
  s["groups"] = nlohmann::json::array();
  std::vector<SuitePicture> pictures;
  for (int i = 0; i < 300; ++i) {
    std::string name = "w";
    name += std::to_string(i);
    for (const char* label : {"dep", "vph", "dwa"}) s["groups"].push_back(Group(label, name, 10, 7, 0.4, 0.9));
    pictures.push_back({name, {}, "pictures/" + name + ".png", "pictures/thumbnails/" + name + ".png"});
  }
  const std::string html = SuiteReportPage(s, pictures, HtmlOptions{});
  EXPECT_EQ(CheckBalanced(html), "");
  EXPECT_EQ(html.find("data:image"), std::string::npos);
  EXPECT_EQ(html.find("<h3 id=\"scenario-"), std::string::npos);  // no section per scenario
  EXPECT_EQ(Count(html, "class=\"thumb\""), 900u);
  EXPECT_NE(html.find("<a href=\"pictures/w17.png\"><img src=\"pictures/thumbnails/w17.png\""),
            std::string::npos);
  EXPECT_NE(html.find("<table id=\"groups\" class=\"sortable\">"), std::string::npos);
  // A sortable number cell carries its value: success rate 7/10.
  EXPECT_NE(html.find("<td class=\"num\" data-v=\"0.69999999999999996\">0.70</td>"), std::string::npos);
  // Bounded: 900 groups in under 3 KB each, where 300 embedded pictures would be 44 MB.
  EXPECT_LT(html.size(), 900u * 3000u);
  // At the threshold the pictures are still embedded (given as bytes here).
  nlohmann::json few = Summary();
  few["groups"] = nlohmann::json::array();
  std::vector<SuitePicture> bytes;
  for (int i = 0; i < HtmlOptions{}.max_embedded_scenarios; ++i) {
    std::string name = "w";
    name += std::to_string(i);
    few["groups"].push_back(Group("dep", name, 10, 7, 0.4, 0.9));
    bytes.push_back({name, {0x89, 'P', 'N', 'G'}, ""});
  }
  EXPECT_EQ(Count(SuiteReportPage(few, bytes, HtmlOptions{}), "data:image/png;base64,"), 20u);
}

TEST(SuitePage, ShowsTheDifficultyFigure) {
  const std::vector<unsigned char> fake_png = {0x89, 'P', 'N', 'G', 1};
  const std::string html =
      SuiteReportPage(Summary(), {{"", fake_png, "", "", true}}, HtmlOptions{});
  EXPECT_NE(html.find("<h2>Success against difficulty</h2>"), std::string::npos);
  EXPECT_EQ(Count(html, "data:image/png;base64,"), 1u);
  EXPECT_EQ(SuiteReportPage(Summary(), {}, HtmlOptions{}).find("Success against difficulty"),
            std::string::npos);
}

}  // namespace
}  // namespace depbench::report
