// `depbench run SCENARIO.yaml --planner NAME[,NAME...]`: one scenario, one seed, each
// planner in turn; per-planner folders and a comparison when there are several.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/commands.h"
#include "apps/run_support.h"
#include "planners/config.h"
#include "report/atomic_file.h"
#include "report/html.h"
#include "report/plot/plot.h"
#include "sim/runner.h"
#include "sim/strict_yaml.h"
#include "suites/progress.h"
#include "suites/suite_file.h"

namespace depbench::apps {
namespace {

struct RunArgs {
  std::string scenario;
  std::string planners;
  SeedOption seed;
  std::string out;
  std::vector<std::string> settings;
  bool force = false;
  bool no_png = false;
  bool no_cycles = false;
  // Numbers as given, checked by Run() (CLI11 would take "nan").
  std::string log_rate_hz = "50";
  std::string danger_distance = "0.10";
  std::string wall_budget_s;  // empty: suites::kDefaultWallBudgetS
};

// --log-rate: from a sample every 10 s to 1 kHz, 5x the default physics rate (a run logs
// at most once per physics step anyway). --danger-distance: clearance is measured up to
// sim::RunOptions::clearance_search = 2 m, so a larger threshold would count every step.
// --wall-budget: 0 (none) up to a finite guard.
constexpr double kMinLogRateHz = 0.1, kMaxLogRateHz = 1000.0;
constexpr double kMaxDangerDistance = 2.0;
constexpr double kMaxWallBudgetS = 1e9;

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

void PrintTable(const std::vector<sim::RunRecord>& records,
                const std::vector<report::RunMetrics>& metrics,
                const std::vector<report::CpuMetrics>& cpu) {
  std::printf("%-12s %-10s %8s %9s %6s %9s %5s %11s\n", "planner", "outcome", "time_s", "path_m",
              "eff", "min_clr_m", "coll", "plan_med_us");
  for (std::size_t i = 0; i < records.size(); ++i) {
    std::printf("%-12s %-10s %8.2f %9.2f %6.3f %9.3f %5d %11.2f\n", records[i].planner.c_str(),
                sim::ToString(records[i].outcome), metrics[i].time_s, metrics[i].path_length_m,
                metrics[i].path_efficiency, metrics[i].min_clearance_m, metrics[i].collisions,
                cpu[i].planner_us.median);
  }
}

// OUT/report.html (report/html.h). The pictures WriteRun already drew are read back from
// their files rather than drawn a second time; `pictures` may hold the comparison.
bool WriteReportPage(const std::string& out, const sim::Scenario& scenario,
                     const std::vector<std::string>& names,
                     const std::vector<const sim::RunRecord*>& runs,
                     const std::vector<report::RunMetrics>& metrics,
                     const std::vector<report::CpuMetrics>& cpu, bool png,
                     report::RunReportPictures* pictures, std::string* error) {
  report::HtmlOptions options;
  options.pictures = png;
  if (png) {
    for (const std::string& name : names) {
      const std::filesystem::path dir =
          names.size() == 1 ? std::filesystem::path(out) : std::filesystem::path(out) / name;
      std::string trajectory, timeseries;
      if (!report::ReadFile((dir / "trajectory.png").string(), &trajectory, error) ||
          !report::ReadFile((dir / "timeseries.png").string(), &timeseries, error)) {
        return false;
      }
      // One run: its trajectory is the overview; several: each is shown folded.
      auto& target = names.size() == 1 ? pictures->overview_png : pictures->trajectory_png.emplace_back();
      target.assign(trajectory.begin(), trajectory.end());
      pictures->timeseries_png.emplace_back(timeseries.begin(), timeseries.end());
    }
  }
  return report::WriteRunReportHtml((std::filesystem::path(out) / "report.html").string(), scenario,
                                    runs, metrics, cpu, *pictures, options, error);
}

int Run(const RunArgs& args) {
  sim::Scenario scenario;
  std::string error;
  std::uint64_t seed_flag = 0;
  sim::RunOptions options;
  if ((!args.seed.text.empty() && !args.seed.Parse("--seed", &seed_flag, &error)) ||
      !ParseNumberFlag("--log-rate", args.log_rate_hz, kMinLogRateHz, kMaxLogRateHz, "Hz",
                       &options.log_rate_hz, &error) ||
      !ParseNumberFlag("--danger-distance", args.danger_distance, 0.0, kMaxDangerDistance, "m",
                       &options.danger_distance, &error)) {
    return BadInput(error);
  }
  options.wall_budget_s = suites::kDefaultWallBudgetS;
  if (!args.wall_budget_s.empty() &&
      !ParseNumberFlag("--wall-budget", args.wall_budget_s, 0.0, kMaxWallBudgetS, "s",
                       &options.wall_budget_s, &error)) {
    return BadInput(error);
  }
  if (!LoadScenarioWithSettings(args.scenario, args.settings, &scenario, &error)) {
    return BadInput(error);
  }
  std::vector<std::string> names = SplitCommas(args.planners.empty() ? scenario.planner : args.planners);
  if (names.empty()) return BadInput("--planner: no planner named");
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t k = 0; k < i; ++k) {
      if (names[i] == names[k]) return BadInput("--planner: '" + names[i] + "' named twice");
    }
    if (!sim::CheckPlanner(scenario, names[i], {}, &error)) return BadInput(error);
  }
  const std::uint64_t seed = args.seed.text.empty() ? scenario.seed : seed_flag;
  const std::string out = args.out.empty() ? ("out/" + scenario.name) : args.out;
  if (!CheckOutputDir(out, args.force, &error)) return BadInput(error);

  RunOutputOptions output;
  output.png = !args.no_png;
  output.cycles = !args.no_cycles;

  std::vector<sim::RunRecord> records;
  std::vector<report::RunMetrics> metrics(names.size());
  std::vector<report::CpuMetrics> cpu(names.size());
  const bool terminal = suites::StderrIsTerminal();
  for (std::size_t i = 0; i < names.size(); ++i) {
    // A run longer than a second of wall clock shows its simulated time against the limit
    // (suites/progress.h); shorter runs print nothing.
    suites::ProgressPrinter printer(stderr, terminal, "run " + names[i] + ": ");
    const auto wall0 = std::chrono::steady_clock::now();
    const double limit = scenario.limits.time_limit;
    auto line = [&](double sim_s) {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      char buf[160];
      std::snprintf(buf, sizeof buf, "simulated %.1f of %.1f s (%d %%), %.1f s wall", sim_s, limit,
                    static_cast<int>(100.0 * std::min(1.0, sim_s / limit)), wall);
      return std::pair<std::string, double>(buf, wall);
    };
    options.progress = [&](double sim_s) {
      const auto [text, wall] = line(sim_s);
      printer.Update(text, wall, false);
    };
    options.progress_interval_s = terminal ? 0.5 : 1.0;
    try {
      records.push_back(sim::RunEpisode(scenario, names[i], {}, seed, options));
      if (printer.printed() > 0) {
        const auto [text, wall] = line(records.back().sim_time_s);
        printer.Update(text, wall, true);
      }
    } catch (const std::exception& e) {
      // A valid scenario should never get here; if it does, the run is an error, not an abort.
      sim::RunRecord failed;
      failed.scenario = scenario.name;
      failed.planner = names[i];
      failed.seed = seed;
      failed.outcome = sim::Outcome::kError;
      failed.message = sim::yaml::Escape(std::string("run threw: ") + e.what());
      records.push_back(std::move(failed));
    }
    options.progress = {};  // it refers to this iteration's printer
    const std::string dir =
        names.size() == 1 ? out : (std::filesystem::path(out) / names[i]).string();
    if (!WriteRun(dir, scenario, records.back(), output, &metrics[i], &cpu[i], &error)) {
      return IoFailure(error);
    }
    std::cout << scenario.name << " / " << names[i] << ": " << sim::ToString(records.back().outcome)
              << " after " << metrics[i].time_s << " s (" << records.back().message << ") -> "
              << (std::filesystem::path(dir) / "run.json").string() << "\n";
  }
  std::vector<const sim::RunRecord*> runs;
  for (const sim::RunRecord& r : records) runs.push_back(&r);
  report::RunReportPictures pictures;  // for OUT/report.html
  if (names.size() > 1 && output.png) {
    const std::string png = (std::filesystem::path(out) / "comparison.png").string();
    std::vector<unsigned char> bytes;
    if (!report::RenderComparisonPng(scenario, runs, report::PlotOptions{}, &bytes, &error) ||
        !report::WritePngFile(png, bytes, &error)) {
      return IoFailure(error);
    }
    std::cout << "comparison picture: " << png << "\n";
    pictures.overview_png = std::move(bytes);
  }
  if (!WriteReportPage(out, scenario, names, runs, metrics, cpu, output.png, &pictures, &error)) {
    return IoFailure(error);
  }
  std::cout << "report: " << (std::filesystem::path(out) / "report.html").string() << "\n";
  PrintTable(records, metrics, cpu);
  std::cout << "output: " << out << "\n";
  return kExitOk;
}

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Simulate one scenario until the goal (position, then heading), a collision, the time "
      "limit or 'stuck'. Writes OUT/run.json (outcome, metrics, cpu, trajectory_hash, config), "
      "OUT/trajectory.csv, OUT/cycles.json, OUT/scenario.yaml and PNGs; with several planners "
      "OUT/<planner>/... and OUT/comparison.png; always OUT/report.html (pictures, metrics, "
      "CPU table on one page). A run over --wall-budget ends as outcome error. Exit 0 when the "
      "runs completed, whatever their outcome; 2 on bad input; 3 on an I/O failure.");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file (see scenarios/README.md)")
      ->required();
  cmd->add_option("--planner,-p", args->planners,
                  "Planner name, or several separated by commas (dep,vph); default: the "
                  "scenario's 'planner' key. See list-planners.");
  cmd->add_option("--seed", args->seed.text,
                  "Run seed, a whole number in [0, 2^64 - 1] (default: the scenario's 'seed')");
  cmd->add_option("--out,-o", args->out, "Output folder (default: out/<scenario name>)");
  cmd->add_option("--set", args->settings,
                  "Override a scenario value: key=value with the file's key path, e.g. "
                  "lidar.beams=180, controller.kp=1.0, planners.dep.w_angle=0 (or dep.w_angle=0). "
                  "Repeatable.")
      ->take_all();
  cmd->add_flag("--force", args->force, "Overwrite a non-empty output folder");
  cmd->add_flag("--no-png", args->no_png, "Do not render the PNG pictures");
  cmd->add_flag("--no-cycles", args->no_cycles, "Do not write cycles.json (per-cycle diagnostics)");
  cmd->add_option("--log-rate", args->log_rate_hz,
                  "Trajectory logging rate in Hz, in [0.1, 1000] (default 50)");
  cmd->add_option("--danger-distance", args->danger_distance,
                  "Clearance in metres at or below which time counts as in danger, in [0, 2] "
                  "(default 0.10)");
  cmd->add_option("--wall-budget", args->wall_budget_s,
                  "Wall-clock seconds a run may take before it ends as outcome error; 0 = none "
                  "(default 300, as `suite`: 100x a typical run, so only a hang or a runaway "
                  "reaches it)");
  cmd->callback([args, exit_code] { *exit_code = Run(*args); });
}

}  // namespace depbench::apps
