#include "report/suite_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>

#include "planners/error.h"
#include "report/atomic_file.h"
#include "report/difficulty.h"
#include "report/json_text.h"
#include "report/metrics.h"

namespace depbench::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using planners::Fail;

// A number from run.json; null and absent read as NaN (JSON has no infinity).
double Get(const json& j, const char* a, const char* b = nullptr, const char* c = nullptr) {
  const json* p = &j;
  for (const char* k : {a, b, c}) {
    if (!k) break;
    if (!p->is_object() || !p->contains(k)) return kNaN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : kNaN;
}

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json ToJson(const QuartileSummary& q) {
  return {{"n", q.n}, {"median", Num(q.median)}, {"q1", Num(q.q1)}, {"q3", Num(q.q3)},
          {"iqr", Num(q.iqr)}};
}

// What the summary needs of one run file, read once and the file's JSON dropped: memory per
// run is these few numbers (about 0.3 KB), not the file, so a suite of 10 000 runs summarises
// in a few MB (docs/performance.md).
struct Run {
  std::string label;
  std::string scenario;
  std::string planner;  // the planner's name ("planner" of the run file)
  int trial = 0;
  std::string outcome;
  double time_s = kNaN, path_length_m = kNaN, path_efficiency = kNaN, min_clearance_m = kNaN;
  double spl = kNaN, barn_score = kNaN;
  std::vector<double> difficulty;  // DifficultyKeys() order
  bool has_cpu = false;
  double plan_median = kNaN, plan_p95 = kNaN, plan_cpu_median = kNaN, cpu_pct_mean = kNaN,
         cpu_pct_median = kNaN, rtf = kNaN, plan_max = kNaN, cpu_pct_max = kNaN, wall = kNaN;
};

Run FromJson(std::string label, std::string scenario, int trial, const json& d) {
  Run r;
  r.label = std::move(label);
  r.scenario = std::move(scenario);
  r.trial = trial;
  r.planner = d.value("planner", r.label);
  r.outcome = d.value("outcome", "error");
  r.time_s = Get(d, "metrics", "time_s");
  r.path_length_m = Get(d, "metrics", "path_length_m");
  r.path_efficiency = Get(d, "metrics", "path_efficiency");
  r.min_clearance_m = Get(d, "metrics", "min_clearance_m");
  r.spl = Get(d, "metrics", "spl");
  r.barn_score = Get(d, "metrics", "barn_score");
  for (const DifficultyKey& k : DifficultyKeys()) r.difficulty.push_back(Get(d, "difficulty", k.key));
  r.has_cpu = d.contains("cpu");
  if (r.has_cpu) {
    r.plan_median = Get(d, "cpu", "planner_us", "median");
    r.plan_p95 = Get(d, "cpu", "planner_us", "p95");
    r.plan_cpu_median = Get(d, "cpu", "planner_cpu_us", "median");
    r.cpu_pct_mean = Get(d, "cpu", "planner_cpu_percent", "mean");
    r.cpu_pct_median = Get(d, "cpu", "planner_cpu_percent", "median");
    r.rtf = Get(d, "cpu", "real_time_factor");
    r.plan_max = Get(d, "cpu", "planner_us", "max");
    r.cpu_pct_max = Get(d, "cpu", "planner_cpu_percent", "max");
    r.wall = Get(d, "cpu", "wall_s");
  }
  return r;
}

// `prefix` + key for every leaf of `j` ("metrics.time_s"), arrays kept whole: one flat object
// per run, so pandas.read_json(lines=True) gives one column per figure. "config" is left out:
// it is stored once per group (runs/<label>/<scenario>/config.json).
void Flatten(const json& j, const std::string& prefix, json* out) {
  for (const auto& [key, value] : j.items()) {
    if (prefix.empty() && key == "config") continue;
    if (value.is_object() && !value.empty()) {
      Flatten(value, prefix + key + ".", out);
    } else {
      (*out)[prefix + key] = value;
    }
  }
}

// Median of finite values, NaN when none.
double MedianOf(std::vector<double> v) {
  std::erase_if(v, [](double x) { return !std::isfinite(x); });
  return v.empty() ? kNaN : Percentile(std::move(v), 0.5);
}

double MeanOf(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? kNaN : sum / static_cast<double>(v.size());
}

// One world of the suite (a scenario instance of one trial, shared by every label) with its
// difficulty index.
struct World {
  std::string scenario;
  int trial = 0;
  std::vector<double> metrics;  // DifficultyKeys() order
  double index = 0.0;
};

// Success against difficulty (docs/suites.md): worlds with all five metrics finite, each
// metric z-scored over those worlds and signed so that larger is harder, the index their mean;
// worlds sorted by index into kDifficultyBins bins of (nearly) equal size; per label the
// success rate in each bin. Null when no world has all five.
json DifficultyBins(const std::vector<Run>& runs) {
  const std::vector<DifficultyKey>& keys = DifficultyKeys();
  std::map<std::pair<std::string, int>, World> by_instance;
  for (const Run& r : runs) {
    const auto key = std::pair{r.scenario, r.trial};
    if (by_instance.count(key)) continue;
    World w{r.scenario, r.trial, r.difficulty, 0.0};
    if (std::all_of(w.metrics.begin(), w.metrics.end(), [](double v) { return std::isfinite(v); })) {
      by_instance.emplace(key, std::move(w));
    }
  }
  if (by_instance.empty()) return nullptr;
  std::vector<World> worlds;
  for (auto& [key, w] : by_instance) worlds.push_back(std::move(w));
  const double count = static_cast<double>(worlds.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    double mean = 0.0, var = 0.0;
    for (const World& w : worlds) mean += w.metrics[k] / count;
    for (const World& w : worlds) var += (w.metrics[k] - mean) * (w.metrics[k] - mean) / count;
    const double sd = std::sqrt(var);
    for (World& w : worlds) {
      const double z = sd > 0.0 ? (w.metrics[k] - mean) / sd : 0.0;
      w.index += (keys[k].higher_is_harder ? z : -z) / static_cast<double>(keys.size());
    }
  }
  std::sort(worlds.begin(), worlds.end(), [](const World& a, const World& b) {
    if (a.index != b.index) return a.index < b.index;
    if (a.scenario != b.scenario) return a.scenario < b.scenario;
    return a.trial < b.trial;
  });
  const std::size_t n_bins = std::min<std::size_t>(kDifficultyBins, worlds.size());
  std::map<std::pair<std::string, int>, std::size_t> bin_of;
  json bins = json::array();
  for (std::size_t b = 0; b < n_bins; ++b) {
    const std::size_t first = b * worlds.size() / n_bins, last = (b + 1) * worlds.size() / n_bins;
    std::vector<double> index;
    for (std::size_t i = first; i < last; ++i) {
      bin_of[{worlds[i].scenario, worlds[i].trial}] = b;
      index.push_back(worlds[i].index);
    }
    bins.push_back({{"worlds", last - first},
                    {"index_low", Num(index.front())},
                    {"index_high", Num(index.back())},
                    {"index_median", Num(Percentile(index, 0.5))}});
  }
  std::map<std::string, std::pair<std::vector<int>, std::vector<int>>> per_label;  // n, successes
  for (const Run& r : runs) {
    const auto it = bin_of.find({r.scenario, r.trial});
    if (it == bin_of.end()) continue;
    auto& [n, ok] = per_label[r.label];
    n.resize(n_bins, 0);
    ok.resize(n_bins, 0);
    ++n[it->second];
    if (r.outcome == "success") ++ok[it->second];
  }
  json planners = json::array();
  for (const auto& [label, counts] : per_label) {
    json p{{"planner", label}, {"n", counts.first}, {"successes", counts.second}};
    json rate = json::array(), low = json::array(), high = json::array();
    for (std::size_t b = 0; b < n_bins; ++b) {
      const int n = counts.first[b], ok = counts.second[b];
      const Interval ci = WilsonInterval(ok, n);
      rate.push_back(n > 0 ? Num(static_cast<double>(ok) / n) : json(nullptr));
      low.push_back(ci.low);
      high.push_back(ci.high);
    }
    p["success_rate"] = std::move(rate);
    p["wilson_low"] = std::move(low);
    p["wilson_high"] = std::move(high);
    planners.push_back(std::move(p));
  }
  return {{"worlds", worlds.size()}, {"bins", std::move(bins)}, {"planners", std::move(planners)}};
}

json Group(const std::vector<const Run*>& runs) {
  int n = 0, successes = 0, collisions = 0, timeouts = 0, stuck = 0, errors = 0;
  std::vector<double> time, length, efficiency, clearance, spl, barn;
  std::map<std::string, std::vector<double>> difficulty;
  std::vector<double> plan_median, plan_p95, plan_cpu_median, cpu_pct_mean, cpu_pct_median,
      rtf, wall;
  double plan_max = kNaN, cpu_pct_max = kNaN, wall_total = 0.0;
  for (const Run* r : runs) {
    ++n;
    const std::string& outcome = r->outcome;
    if (outcome == "success") {
      ++successes;
      for (auto [vec, v] : {std::pair{&time, r->time_s}, {&length, r->path_length_m},
                            {&efficiency, r->path_efficiency}, {&clearance, r->min_clearance_m}}) {
        if (std::isfinite(v)) vec->push_back(v);
      }
    } else if (outcome == "collision") {
      ++collisions;
    } else if (outcome == "timeout") {
      ++timeouts;
    } else if (outcome == "stuck") {
      ++stuck;
    } else {
      ++errors;
    }
    // SPL: mean over every run with a failed (or error) run counting 0 (Anderson et al.).
    spl.push_back(std::isfinite(r->spl) ? r->spl : 0.0);
    barn.push_back(std::isfinite(r->barn_score) ? r->barn_score : 0.0);
    for (std::size_t k = 0; k < DifficultyKeys().size(); ++k) {
      if (std::isfinite(r->difficulty[k])) difficulty[DifficultyKeys()[k].key].push_back(r->difficulty[k]);
    }
    if (r->has_cpu) {
      plan_median.push_back(r->plan_median);
      plan_p95.push_back(r->plan_p95);
      plan_cpu_median.push_back(r->plan_cpu_median);
      cpu_pct_mean.push_back(r->cpu_pct_mean);
      cpu_pct_median.push_back(r->cpu_pct_median);
      rtf.push_back(r->rtf);
      const double m = r->plan_max;
      if (std::isfinite(m)) plan_max = std::isfinite(plan_max) ? std::max(plan_max, m) : m;
      const double pm = r->cpu_pct_max;
      if (std::isfinite(pm)) cpu_pct_max = std::isfinite(cpu_pct_max) ? std::max(cpu_pct_max, pm) : pm;
      if (std::isfinite(r->wall)) wall_total += r->wall;
    }
  }
  const Interval ci = WilsonInterval(successes, n);
  double spl_mean = 0.0;
  for (double x : spl) spl_mean += x;
  spl_mean = spl.empty() ? kNaN : spl_mean / static_cast<double>(spl.size());
  json g;
  g["n"] = n;
  g["successes"] = successes;
  g["success_rate"] = n > 0 ? static_cast<double>(successes) / n : 0.0;
  g["wilson_low"] = ci.low;
  g["wilson_high"] = ci.high;
  g["collisions"] = collisions;
  g["timeouts"] = timeouts;
  g["stuck"] = stuck;
  g["errors"] = errors;
  g["time_s"] = ToJson(Quartiles(time));
  g["path_length_m"] = ToJson(Quartiles(length));
  g["path_efficiency"] = ToJson(Quartiles(efficiency));
  g["min_clearance_m"] = ToJson(Quartiles(clearance));
  g["spl"] = Num(spl_mean);
  g["barn_score"] = Num(MeanOf(barn));
  json diff;
  for (const DifficultyKey& k : DifficultyKeys()) diff[k.key] = ToJson(Quartiles(difficulty[k.key]));
  g["difficulty"] = std::move(diff);
  json cpu;
  cpu["planner_us_median"] = Num(MedianOf(plan_median));
  cpu["planner_us_p95_median"] = Num(MedianOf(plan_p95));
  cpu["planner_us_max"] = Num(plan_max);
  cpu["planner_cpu_us_median"] = Num(MedianOf(plan_cpu_median));
  cpu["planner_cpu_percent_mean"] = Num(MedianOf(cpu_pct_mean));
  cpu["planner_cpu_percent_median"] = Num(MedianOf(cpu_pct_median));
  cpu["planner_cpu_percent_max"] = Num(cpu_pct_max);
  cpu["real_time_factor_median"] = Num(MedianOf(rtf));
  cpu["wall_s_total"] = wall_total;
  g["cpu"] = std::move(cpu);
  return g;
}

bool ParseTrial(const std::string& file, int* trial) {
  const std::string prefix = "trial_", suffix = ".json";
  if (file.size() <= prefix.size() + suffix.size() || file.rfind(prefix, 0) != 0 ||
      file.substr(file.size() - suffix.size()) != suffix) {
    return false;
  }
  const std::string digits = file.substr(prefix.size(), file.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  *trial = std::stoi(digits);
  return true;
}

std::vector<std::string> SortedDirs(const fs::path& p) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p, ec)) {
    if (e.is_directory(ec)) out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Appends pieces one by one: "lit" + std::string chains trip GCC 12's false -Wrestrict.
void Cat(std::string& out, std::initializer_list<std::string_view> parts) {
  for (std::string_view p : parts) out.append(p);
}

std::string Fmt(const json& v, const char* format) {
  if (!v.is_number()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v.get<double>());
  return buf;
}

struct Column {
  const char* title;
  std::string (*cell)(const json& g);
};

std::string Rate(const json& g) {
  return Fmt(g["success_rate"], "%.2f") + " [" + Fmt(g["wilson_low"], "%.2f") + ", " +
         Fmt(g["wilson_high"], "%.2f") + "]";
}
std::string MedIqr(const json& q, const char* f) {
  return Fmt(q["median"], f) + " (" + Fmt(q["iqr"], f) + ")";
}

const std::vector<Column>& ResultColumns() {
  static const std::vector<Column> cols = {
      {"planner", [](const json& g) { return g["planner"].get<std::string>(); }},
      {"scenario", [](const json& g) { return g["scenario"].get<std::string>(); }},
      {"n", [](const json& g) { return std::to_string(g["n"].get<int>()); }},
      {"success", [](const json& g) { return std::to_string(g["successes"].get<int>()); }},
      {"rate [95% Wilson]", Rate},
      {"coll", [](const json& g) { return std::to_string(g["collisions"].get<int>()); }},
      {"timeout", [](const json& g) { return std::to_string(g["timeouts"].get<int>()); }},
      {"stuck", [](const json& g) { return std::to_string(g["stuck"].get<int>()); }},
      {"error", [](const json& g) { return std::to_string(g["errors"].get<int>()); }},
      {"time s, median (IQR)", [](const json& g) { return MedIqr(g["time_s"], "%.1f"); }},
      {"path m", [](const json& g) { return MedIqr(g["path_length_m"], "%.2f"); }},
      {"efficiency", [](const json& g) { return MedIqr(g["path_efficiency"], "%.3f"); }},
      {"min clearance m", [](const json& g) { return MedIqr(g["min_clearance_m"], "%.3f"); }},
      {"SPL", [](const json& g) { return Fmt(g["spl"], "%.3f"); }},
      {"BARN", [](const json& g) { return Fmt(g.value("barn_score", json()), "%.3f"); }},
  };
  return cols;
}

const std::vector<Column>& CpuColumns() {
  static const std::vector<Column> cols = {
      {"planner", [](const json& g) { return g["planner"].get<std::string>(); }},
      {"scenario", [](const json& g) { return g["scenario"].get<std::string>(); }},
      {"plan us median", [](const json& g) { return Fmt(g["cpu"]["planner_us_median"], "%.1f"); }},
      {"plan us p95", [](const json& g) { return Fmt(g["cpu"]["planner_us_p95_median"], "%.1f"); }},
      {"plan us max", [](const json& g) { return Fmt(g["cpu"]["planner_us_max"], "%.1f"); }},
      {"cpu % mean", [](const json& g) { return Fmt(g["cpu"]["planner_cpu_percent_mean"], "%.3f"); }},
      {"cpu % max", [](const json& g) { return Fmt(g["cpu"]["planner_cpu_percent_max"], "%.3f"); }},
      {"real-time factor", [](const json& g) { return Fmt(g["cpu"]["real_time_factor_median"], "%.1f"); }},
  };
  return cols;
}

std::string MarkdownTable(const std::vector<Column>& cols, const json& rows) {
  std::string out = "|";
  for (const Column& c : cols) Cat(out, {" ", c.title, " |"});
  out += "\n|";
  for (std::size_t i = 0; i < cols.size(); ++i) out += "---|";
  out += "\n";
  for (const json& g : rows) {
    out += "|";
    for (const Column& c : cols) Cat(out, {" ", c.cell(g), " |"});
    out += "\n";
  }
  return out;
}


// Per scenario, the difficulty of its worlds (the same for every label: taken from the first);
// then success per difficulty bin.
std::string DifficultyMarkdown(const json& summary) {
  std::string out;
  std::map<std::string, const json*> first;  // scenario -> its first group, sorted
  for (const json& g : summary["groups"]) first.emplace(g["scenario"].get<std::string>(), &g);
  if (!first.empty()) {
    out += "\n## Difficulty of the worlds (Perille et al. 2020), median (IQR)\n\n| scenario | worlds |";
    for (const DifficultyKey& k : DifficultyKeys()) Cat(out, {" ", k.key, " |"});
    out += "\n|---|---|";
    for (std::size_t i = 0; i < DifficultyKeys().size(); ++i) out += "---|";
    out += "\n";
    for (const auto& [scenario, g] : first) {
      const json& d = g->value("difficulty", json::object());
      Cat(out, {"| ", scenario, " | ", std::to_string((*g)["n"].get<int>()), " |"});
      for (const DifficultyKey& k : DifficultyKeys()) {
        Cat(out, {" ", d.contains(k.key) ? MedIqr(d[k.key], "%.3f") : std::string("-"), " |"});
      }
      out += "\n";
    }
  }
  SuccessByDifficulty bins;
  if (!ReadSuccessByDifficulty(summary, &bins, nullptr)) return out;
  out += "\n## Success rate [95% Wilson] by difficulty index (bins of equal world count)\n\n| bin | worlds | index |";
  for (const auto& p : bins.planners) Cat(out, {" ", p.label, " |"});
  out += "\n|---|---|---|";
  for (std::size_t i = 0; i < bins.planners.size(); ++i) out += "---|";
  out += "\n";
  for (std::size_t b = 0; b < bins.bins.size(); ++b) {
    Cat(out, {"| ", std::to_string(b + 1), " | ", std::to_string(bins.bins[b].worlds), " | ",
              Fmt(json(bins.bins[b].index_low), "%.2f"), " to ", Fmt(json(bins.bins[b].index_high), "%.2f"), " |"});
    for (const auto& p : bins.planners) {
      Cat(out, {" ", Fmt(Num(p.success_rate[b]), "%.2f"), " [", Fmt(json(p.wilson_low[b]), "%.2f"), ", ",
                Fmt(json(p.wilson_high[b]), "%.2f"), "] |"});
    }
    out += "\n";
  }
  return out;
}

}  // namespace

Interval WilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::clamp(centre - half, 0.0, 1.0), std::clamp(centre + half, 0.0, 1.0)};
}

QuartileSummary Quartiles(const std::vector<double>& values) {
  QuartileSummary q;
  q.n = static_cast<int>(values.size());
  if (values.empty()) {
    q.median = q.q1 = q.q3 = q.iqr = kNaN;
    return q;
  }
  q.median = Percentile(values, 0.5);
  q.q1 = Percentile(values, 0.25);
  q.q3 = Percentile(values, 0.75);
  q.iqr = q.q3 - q.q1;
  return q;
}

bool SummarizeRuns(const std::string& dir, const std::string& suite_name, json* summary,
                   std::string* error) {
  return SummarizeRuns(dir, suite_name, "", summary, error);
}

bool SummarizeRuns(const std::string& dir, const std::string& suite_name,
                   const std::string& records_path, json* summary, std::string* error) {
  const fs::path runs_dir = fs::path(dir) / "runs";
  std::error_code ec;
  if (!fs::is_directory(runs_dir, ec)) return Fail(error, runs_dir.string() + ": no runs folder");
  std::optional<AtomicFileWriter> records;
  if (!records_path.empty()) records.emplace(records_path);
  std::vector<Run> runs;
  for (const std::string& label : SortedDirs(runs_dir)) {
    for (const std::string& scenario : SortedDirs(runs_dir / label)) {
      std::vector<std::pair<int, fs::path>> files;
      for (const auto& e : fs::directory_iterator(runs_dir / label / scenario, ec)) {
        int trial = 0;
        if (!e.is_regular_file(ec) || !ParseTrial(e.path().filename().string(), &trial)) continue;
        files.emplace_back(trial, e.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& [trial, path] : files) {
        std::string text;
        if (!ReadFile(path.string(), &text, error)) return false;
        json data;
        if (!ParseJsonText(path.string(), text, &data, error)) return false;
        if (!data.is_object() || !data.contains("outcome")) {
          return Fail(error, path.string() + ": not a run file (no 'outcome')");
        }
        if (records) {
          json flat = json::object();
          flat["label"] = label;
          flat["scenario"] = scenario;
          flat["trial"] = trial;
          Flatten(data, "", &flat);
          if (!records->Append(flat.dump() + "\n", error)) return false;
        }
        runs.push_back(FromJson(label, scenario, trial, data));
      }
    }
  }
  if (records && !records->Commit(error)) return false;
  json groups = json::array(), overall = json::array();
  std::map<std::string, std::vector<const Run*>> by_label;
  std::map<std::pair<std::string, std::string>, std::vector<const Run*>> by_group;
  for (const Run& r : runs) {
    by_label[r.label].push_back(&r);
    by_group[{r.label, r.scenario}].push_back(&r);
  }
  for (const auto& [key, members] : by_group) {
    json g = Group(members);
    g["planner"] = key.first;
    g["planner_name"] = members.front()->planner;
    g["scenario"] = key.second;
    groups.push_back(std::move(g));
  }
  for (const auto& [label, members] : by_label) {
    json g = Group(members);
    g["planner"] = label;
    g["planner_name"] = members.front()->planner;
    g["scenario"] = "ALL";
    overall.push_back(std::move(g));
  }
  json s;
  s["suite"] = suite_name;
  s["runs"] = runs.size();
  s["groups"] = std::move(groups);
  s["overall"] = std::move(overall);
  s["difficulty_bins"] = DifficultyBins(runs);
  *summary = std::move(s);
  return true;
}

bool ReadSuccessByDifficulty(const json& summary, SuccessByDifficulty* out, std::string* error) {
  if (!summary.is_object() || !summary.contains("difficulty_bins") ||
      !summary["difficulty_bins"].is_object()) {
    return Fail(error, "summary has no difficulty bins (no run with all five difficulty metrics)");
  }
  const json& d = summary["difficulty_bins"];
  auto num = [](const json& v) { return v.is_number() ? v.get<double>() : kNaN; };
  SuccessByDifficulty r;
  try {
    for (const json& b : d.at("bins")) {
      r.bins.push_back({b.at("worlds").get<int>(), num(b.at("index_low")), num(b.at("index_high")),
                        num(b.at("index_median"))});
    }
    for (const json& p : d.at("planners")) {
      SuccessByDifficulty::Planner q;
      q.label = p.at("planner").get<std::string>();
      q.n = p.at("n").get<std::vector<int>>();
      for (const json& v : p.at("success_rate")) q.success_rate.push_back(num(v));
      for (const json& v : p.at("wilson_low")) q.wilson_low.push_back(num(v));
      for (const json& v : p.at("wilson_high")) q.wilson_high.push_back(num(v));
      if (q.n.size() != r.bins.size() || q.success_rate.size() != r.bins.size() ||
          q.wilson_low.size() != r.bins.size() || q.wilson_high.size() != r.bins.size()) {
        return Fail(error, "difficulty bins: planner '" + q.label + "' has not one value per bin");
      }
      r.planners.push_back(std::move(q));
    }
  } catch (const json::exception& e) {
    return Fail(error, std::string("difficulty bins: ") + e.what());
  }
  if (r.bins.empty()) return Fail(error, "difficulty bins: none");
  *out = std::move(r);
  return true;
}

json WithoutTiming(const json& summary) {
  json s = summary;
  for (const char* list : {"groups", "overall"}) {
    if (!s.contains(list)) continue;
    for (json& g : s[list]) g.erase("cpu");
  }
  return s;
}

std::string SummaryMarkdown(const json& summary) {
  std::string out = "# Suite " + summary.value("suite", std::string()) + "\n\n";
  out += std::to_string(summary.value("runs", 0)) +
         " runs. Success rate with its 95 % Wilson interval; time, path, efficiency and "
         "clearance are medians (IQR) over successful runs; SPL is the mean over all runs.\n\n";
  out += "## Per planner and scenario\n\n" + MarkdownTable(ResultColumns(), summary["groups"]);
  out += "\n## Per planner, all scenarios\n\n" + MarkdownTable(ResultColumns(), summary["overall"]);
  out += DifficultyMarkdown(summary);
  out += "\n## CPU (timing: machine-dependent, never compared)\n\n" +
         MarkdownTable(CpuColumns(), summary["groups"]);
  return out;
}

std::string SummaryCsv(const json& summary) {
  std::string out =
      "planner,scenario,n,successes,success_rate,wilson_low,wilson_high,collisions,timeouts,"
      "stuck,errors,time_s_median,time_s_iqr,path_length_m_median,path_length_m_iqr,"
      "path_efficiency_median,path_efficiency_iqr,min_clearance_m_median,min_clearance_m_iqr,spl,"
      "planner_us_median,planner_cpu_percent_mean,planner_cpu_percent_max,barn_score";
  for (const DifficultyKey& k : DifficultyKeys()) Cat(out, {",", k.key, "_median"});
  out += "\n";
  auto num = [](const json& v) { return v.is_number() ? Fmt(v, "%.6g") : std::string(); };
  for (const char* list : {"groups", "overall"}) {
    for (const json& g : summary[list]) {
      const auto i = [&](const char* k) { return std::to_string(g[k].get<int>()); };
      Cat(out, {g["planner"].get<std::string>(), ",", g["scenario"].get<std::string>(), ",",
                i("n"), ",", i("successes"), ",", num(g["success_rate"]), ",",
                num(g["wilson_low"]), ",", num(g["wilson_high"]), ",", i("collisions"), ",",
                i("timeouts"), ",", i("stuck"), ",", i("errors")});
      for (const char* k : {"time_s", "path_length_m", "path_efficiency", "min_clearance_m"}) {
        Cat(out, {",", num(g[k]["median"]), ",", num(g[k]["iqr"])});
      }
      Cat(out, {",", num(g["spl"]), ",", num(g["cpu"]["planner_us_median"]), ",",
                num(g["cpu"]["planner_cpu_percent_mean"]), ",",
                num(g["cpu"]["planner_cpu_percent_max"]), ",", num(g.value("barn_score", json()))});
      const json d = g.value("difficulty", json::object());
      for (const DifficultyKey& k : DifficultyKeys()) {
        Cat(out, {",", d.contains(k.key) ? num(d[k.key]["median"]) : std::string()});
      }
      out += "\n";
    }
  }
  return out;
}


bool WriteSummaryFiles(const std::string& dir, const json& summary, std::string* error) {
  const fs::path d(dir);
  return WriteFileAtomic((d / "summary.json").string(), summary.dump(2) + "\n", error) &&
         WriteFileAtomic((d / "summary.md").string(), SummaryMarkdown(summary), error) &&
         WriteFileAtomic((d / "summary.csv").string(), SummaryCsv(summary), error);
}

}  // namespace depbench::report
