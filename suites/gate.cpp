#include "suites/gate.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "planners/error.h"
#include "report/html.h"
#include "report/suite_summary.h"
#include "sim/strict_yaml.h"

namespace depbench::suites {

namespace yaml = sim::yaml;
namespace {

using nlohmann::json;

using planners::Fail;

bool ParseBaseline(const YAML::Node& root, const std::string& source, Baseline* out,
                   std::string* error) {
  if (!yaml::CheckMap(source, root, "", {"groups"}, error)) return false;
  const YAML::Node groups = root["groups"];
  if (!groups || !groups.IsSequence() || groups.size() == 0) {
    return Fail(error, yaml::Error(source, groups ? groups : root, "groups",
                                   "expected a non-empty list of {planner, scenario, "
                                   "min_success_rate}"));
  }
  Baseline b;
  b.source = source;
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const YAML::Node g = groups[i];
    const std::string key = "groups[" + std::to_string(i) + "]";
    if (!yaml::CheckMap(source, g, key,
                        {"planner", "scenario", "min_success_rate", "max_median_time_s"}, error)) {
      return false;
    }
    BaselineEntry e;
    e.where = yaml::Where(source, g);
    for (const char* required : {"planner", "scenario", "min_success_rate"}) {
      if (!g[required]) {
        return Fail(error, yaml::Error(source, g, key + "." + required, "missing (required)"));
      }
    }
    if (!yaml::GetString(source, g["planner"], key + ".planner", &e.planner, error) ||
        !yaml::GetString(source, g["scenario"], key + ".scenario", &e.scenario, error) ||
        !yaml::GetNumber(source, g["min_success_rate"], key + ".min_success_rate",
                         &e.min_success_rate, error)) {
      return false;
    }
    if (e.min_success_rate < 0.0 || e.min_success_rate > 1.0) {
      return Fail(error, yaml::Error(source, g["min_success_rate"], key + ".min_success_rate",
                                     "must be in [0, 1], got " + g["min_success_rate"].Scalar()));
    }
    if (g["max_median_time_s"]) {
      double t = 0.0;
      if (!yaml::GetNumber(source, g["max_median_time_s"], key + ".max_median_time_s", &t, error)) {
        return false;
      }
      if (t <= 0.0) {
        return Fail(error, yaml::Error(source, g["max_median_time_s"], key + ".max_median_time_s",
                                       "must be > 0 s"));
      }
      e.max_median_time_s = t;
    }
    if (!seen.insert({e.planner, e.scenario}).second) {
      return Fail(error, yaml::Error(source, g, key,
                                     "planner '" + e.planner + "' x scenario '" + e.scenario +
                                         "' listed twice"));
    }
    b.entries.push_back(std::move(e));
  }
  *out = std::move(b);
  return true;
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

bool LoadBaselineString(std::string_view text, const std::string& source, Baseline* baseline,
                        std::string* error) {
  YAML::Node root;
  if (yaml::Parse(text, source, yaml::BaselineLimits(), &root, error) &&
      ParseBaseline(root, source, baseline, error)) {
    return true;
  }
  if (error) *error = yaml::Escape(*error);
  return false;
}

bool LoadBaselineFile(const std::string& path, Baseline* baseline, std::string* error) {
  std::string text;
  if (!yaml::ReadFile(path, yaml::BaselineLimits().max_bytes, "baseline", &text, error)) return false;
  return LoadBaselineString(text, path, baseline, error);
}

int MinPassingSuccesses(int n, double min_rate) {
  // The Wilson upper bound grows with the count: the first passing count, by bisection
  // (n may be up to 2^31 - 1).
  if (report::WilsonInterval(n, n).high < min_rate) return n + 1;  // not even n/n passes
  int lo = 0, hi = n;  // the answer is in [lo, hi]
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (report::WilsonInterval(mid, n).high >= min_rate) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

namespace {

// A group's count: a JSON integer in [0, 2^31 - 1]. Read as 64 bits first, so a larger
// value is refused as written instead of being cut to int.
bool Count(const json& g, const char* key, const std::string& where, int* out, std::string* error) {
  constexpr long long kMax = 2147483647;
  if (!g.contains(key) || !g[key].is_number_integer()) {
    return Fail(error, where + "." + key + ": expected a whole number in [0, 2147483647]");
  }
  if (g[key].is_number_unsigned() ? g[key].get<unsigned long long>() > static_cast<unsigned long long>(kMax)
                                  : (g[key].get<long long>() < 0 || g[key].get<long long>() > kMax)) {
    return Fail(error, where + "." + key + ": expected a whole number in [0, 2147483647], got " +
                           g[key].dump());
  }
  *out = static_cast<int>(g[key].get<long long>());
  return true;
}

}  // namespace

bool CheckSummary(const json& summary, const Baseline& baseline, std::vector<GateResult>* results,
                  std::string* error) {
  if (!summary.is_object() || !summary.contains("groups") || !summary["groups"].is_array()) {
    return Fail(error, "summary: expected an object with a \"groups\" list (a suite's summary.json)");
  }
  const json& groups = summary["groups"];
  struct Counts {
    int n = 0;
    int successes = 0;
    const json* group = nullptr;
  };
  std::map<std::pair<std::string, std::string>, Counts> by_key;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const json& g = groups[i];
    const std::string where = "summary: groups[" + std::to_string(i) + "]";
    if (!g.is_object()) return Fail(error, where + ": expected an object");
    for (const char* k : {"planner", "scenario"}) {
      if (!g.contains(k) || !g[k].is_string()) return Fail(error, where + "." + k + ": expected a string");
    }
    Counts c;
    if (!Count(g, "n", where, &c.n, error) || !Count(g, "successes", where, &c.successes, error)) {
      return false;
    }
    if (c.successes > c.n) return Fail(error, where + ": successes > n");
    c.group = &g;
    const auto key = std::make_pair(g["planner"].get<std::string>(), g["scenario"].get<std::string>());
    if (!by_key.emplace(key, c).second) {
      // The last copy would win: a failing group and a passing copy of it would pass.
      return Fail(error, where + ": planner '" + key.first + "' x scenario '" + key.second +
                             "' listed twice (allowed: each group once)");
    }
  }
  results->clear();
  for (const BaselineEntry& e : baseline.entries) {
    GateResult r;
    r.planner = e.planner;
    r.scenario = e.scenario;
    r.min_success_rate = e.min_success_rate;
    const auto it = by_key.find({e.planner, e.scenario});
    if (it == by_key.end()) {
      r.passed = false;
      r.reason = "missing from the summary (baseline " + e.where + ")";
      results->push_back(std::move(r));
      continue;
    }
    const json* found = it->second.group;
    r.n = it->second.n;
    r.successes = it->second.successes;
    r.success_rate = r.n > 0 ? static_cast<double>(r.successes) / r.n : 0.0;
    // Recomputed from the counts rather than read, so an edited summary cannot pass.
    r.wilson_high = report::WilsonInterval(r.successes, r.n).high;
    r.min_passing_successes = MinPassingSuccesses(r.n, e.min_success_rate);
    r.passed = true;
    if (r.n == 0) {
      r.passed = false;
      r.reason = "no runs";
    } else if (r.wilson_high < e.min_success_rate) {
      r.passed = false;
      r.reason = "success " + std::to_string(r.successes) + "/" + std::to_string(r.n) +
                 ": Wilson upper bound " + Fixed(r.wilson_high, 3) + " < min_success_rate " +
                 Fixed(e.min_success_rate, 3) + " (needs >= " +
                 std::to_string(r.min_passing_successes) + "/" + std::to_string(r.n) + ")";
    }
    if (r.passed && e.max_median_time_s) {
      const json* t = nullptr;
      if (found->contains("time_s") && (*found)["time_s"].is_object() &&
          (*found)["time_s"].contains("median")) {
        t = &(*found)["time_s"]["median"];
      }
      if (!t || !t->is_number()) {
        r.passed = false;
        r.reason = "no median time (no successful run) but max_median_time_s is set";
      } else if (t->get<double>() > *e.max_median_time_s) {
        r.passed = false;
        r.reason = "median time " + Fixed(t->get<double>(), 2) + " s > max_median_time_s " +
                   Fixed(*e.max_median_time_s, 2) + " s";
      }
    }
    if (r.passed) {
      r.reason = "success " + std::to_string(r.successes) + "/" + std::to_string(r.n) +
                 ", Wilson upper bound " + Fixed(r.wilson_high, 3) + " >= " +
                 Fixed(e.min_success_rate, 3);
    }
    results->push_back(std::move(r));
  }
  return true;
}

std::string GateTable(const std::vector<GateResult>& results) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-9s %-14s %-16s %7s %6s %6s %6s  %s\n", "result", "planner",
                "scenario", "success", "rate", "w_high", "min", "detail");
  out += line;
  int failed = 0;
  for (const GateResult& r : results) {
    if (!r.passed) ++failed;
    const std::string counts = std::to_string(r.successes) + "/" + std::to_string(r.n);
    std::snprintf(line, sizeof line, "%-9s %-14s %-16s %7s %6.3f %6.3f %6.3f  %s\n",
                  r.passed ? "passed" : "REGRESSED", r.planner.c_str(), r.scenario.c_str(),
                  counts.c_str(), r.success_rate, r.wilson_high, r.min_success_rate,
                  r.reason.c_str());
    out += line;
  }
  out += std::to_string(results.size() - static_cast<std::size_t>(failed)) + " passed, " +
         std::to_string(failed) + " regressed\n";
  return out;
}


std::string GateJUnitXml(const std::vector<GateResult>& results, const std::string& suite_name) {
  int failures = 0;
  for (const GateResult& r : results) failures += r.passed ? 0 : 1;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"depbench\" tests=\"" + std::to_string(results.size()) +
         "\" failures=\"" + std::to_string(failures) + "\">\n";
  out += "  <testsuite name=\"" + report::EscapeXml("depbench.check." + suite_name) + "\" tests=\"" +
         std::to_string(results.size()) + "\" failures=\"" + std::to_string(failures) +
         "\" errors=\"0\">\n";
  for (const GateResult& r : results) {
    out += "    <testcase classname=\"" + report::EscapeXml(r.planner) + "\" name=\"" +
           report::EscapeXml(r.planner + "/" + r.scenario) + "\"";
    if (r.passed) {
      out += "/>\n";
    } else {
      out += ">\n      <failure message=\"" + report::EscapeXml(r.reason) + "\" type=\"regression\">" +
             report::EscapeXml(r.reason) + "</failure>\n    </testcase>\n";
    }
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

}  // namespace depbench::suites
