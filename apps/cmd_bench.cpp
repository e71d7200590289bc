// `depbench bench [--quick] [--json FILE|-]`: the performance figures of issue 7, measured in
// one process (peak RSS in a fresh child of the same binary), printed as JSON.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "planners/registry.h"
#include "apps/run_support.h"
#include "report/atomic_file.h"
#include "suites/perf.h"
#include "sim/runner.h"

namespace depbench::apps {
namespace {

struct BenchArgs {
  bool quick = false;
  std::string json = "-";
  std::string scenario = std::string(DEPBENCH_SOURCE_DIR) + "/scenarios/paper_4_2_corridor.yaml";
  std::string planner = "dep";
  bool rss_child = false;  // hidden: run once, print VmHWM (MiB) and exit
};

// The child: a fresh process image, so VmHWM counts this one run and the binary, nothing the
// parent measured before. Default run options; no files and no PNG (the renderer's OSMesa
// buffer would dominate, and `depbench run --no-png` does not draw it either).
int RssChild(const BenchArgs& args) {
  const double baseline = suites::ReadVmRssMb();
  sim::Scenario scenario;
  std::string error;
  if (!LoadScenarioWithSettings(args.scenario, {}, &scenario, &error)) return BadInput(error);
  const sim::RunRecord rec = sim::RunEpisode(scenario, args.planner, {}, scenario.seed);
  if (rec.outcome == sim::Outcome::kError) return BadInput(rec.message);
  std::printf("%.6f %.6f\n", suites::ReadVmHwmMb(), baseline);
  return kExitOk;
}

// Runs this binary again with the hidden flag and reads the peak and the baseline (MiB) it
// prints; false on failure.
bool ChildPeakRss(const BenchArgs& args, double* peak, double* baseline) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<std::string> argv_s = {"depbench", "bench", "--peak-rss-child", "--scenario",
                                       args.scenario, "--planner", args.planner};
    std::vector<char*> argv;
    for (std::string& s : argv_s) argv.push_back(s.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  char buf[256];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  return std::sscanf(out.c_str(), "%lf %lf", peak, baseline) == 2;
}

void Note(const std::string& s) { std::cerr << "bench: " << s << "\n"; }

int Bench(const BenchArgs& args) {
  if (args.rss_child) return RssChild(args);
  sim::Scenario scenario;
  std::string error;
  if (!LoadScenarioWithSettings(args.scenario, {}, &scenario, &error)) return BadInput(error);
  if (!sim::CheckPlanner(scenario, args.planner, {}, &error)) return BadInput(error);

  suites::BenchFigures f;
  f.quick = args.quick;
  f.scenario = scenario.name;
  f.planner = args.planner;
  f.machine = suites::ReadMachineInfo();

  // Peak RSS first, before this process has threads (fork + exec is safe either way).
  if (!ChildPeakRss(args, &f.peak_rss_mb, &f.baseline_rss_mb)) Note("peak RSS child failed");
  Note("peak_rss_mb " + std::to_string(f.peak_rss_mb) + " (before the run " +
       std::to_string(f.baseline_rss_mb) + ")");

  // Closed-loop run vs bare Box2D work, interleaved so that load changes on the machine hit
  // all alike; one unmeasured round first (caches, allocator, page faults). The bare work is
  // the run's physics steps alone; the same steps with the run's rays through either caster
  // give each caster's cost per beam by difference.
  f.repetitions = args.quick ? 5 : 15;
  f.caster = scenario.lidar.caster == sim::LidarCaster::kBox2d ? "box2d" : "grid";
  std::vector<double> run_wall, bare_wall, box2d_wall, grid_wall, ratio, ratio_box2d;
  for (int rep = -1; rep < f.repetitions; ++rep) {
    const sim::RunRecord rec = sim::RunEpisode(scenario, args.planner, {}, scenario.seed);
    if (rec.outcome == sim::Outcome::kError) return BadInput(rec.message);
    const suites::BareWorkload load = suites::WorkloadOf(scenario, rec);
    const double bare = suites::TimeBareWork(scenario, rec, load, std::nullopt);
    const double box2d = suites::TimeBareWork(scenario, rec, load, sim::LidarCaster::kBox2d);
    const double grid = suites::TimeBareWork(scenario, rec, load, sim::LidarCaster::kGrid);
    if (rep < 0) continue;
    f.sim_time_s = rec.sim_time_s;
    f.steps = load.steps;
    f.rays = load.rays;
    f.trajectory_hash = rec.trajectory_hash;
    run_wall.push_back(rec.wall_s);
    bare_wall.push_back(bare);
    box2d_wall.push_back(box2d);
    grid_wall.push_back(grid);
    ratio.push_back(bare > 0.0 ? rec.wall_s / bare : 0.0);
    ratio_box2d.push_back(box2d > 0.0 ? rec.wall_s / box2d : 0.0);
  }
  f.run_wall_s = suites::Median(run_wall);
  f.bare_wall_s = suites::Median(bare_wall);
  f.bare_box2d_rays_wall_s = suites::Median(box2d_wall);
  f.bare_grid_rays_wall_s = suites::Median(grid_wall);
  f.real_time_factor = f.run_wall_s > 0.0 ? f.sim_time_s / f.run_wall_s : 0.0;
  f.overhead_ratio = suites::Median(ratio);
  f.overhead_ratio_box2d_rays = suites::Median(ratio_box2d);
  if (f.rays > 0) {
    const double per_ray = 1e9 / static_cast<double>(f.rays);
    f.scan_ns_per_beam_box2d = (f.bare_box2d_rays_wall_s - f.bare_wall_s) * per_ray;
    f.scan_ns_per_beam_grid = (f.bare_grid_rays_wall_s - f.bare_wall_s) * per_ray;
  }
  Note("real_time_factor " + std::to_string(f.real_time_factor) + ", overhead_ratio " +
       std::to_string(f.overhead_ratio) + " (against the bare steps; " +
       std::to_string(f.overhead_ratio_box2d_rays) + " against steps + Box2D rays)");
  Note("scan_ns_per_beam box2d " + std::to_string(f.scan_ns_per_beam_box2d) + ", grid " +
       std::to_string(f.scan_ns_per_beam_grid));
  // The casters alone in a world of 320 obstacles (the comparison point).
  {
    const sim::Scenario world = suites::ScalingWorld(320, 1);
    const int reps = args.quick ? 5 : 15;
    f.scan320_ns_per_beam_box2d = suites::ScanNanosPerBeam(world, sim::LidarCaster::kBox2d, 360, 64, reps, 1);
    f.scan320_ns_per_beam_grid = suites::ScanNanosPerBeam(world, sim::LidarCaster::kGrid, 360, 64, reps, 1);
    Note("scan_ns_per_beam_320_obstacles box2d " + std::to_string(f.scan320_ns_per_beam_box2d) +
         ", grid " + std::to_string(f.scan320_ns_per_beam_grid));
  }

  // Planners on one fixed 360-beam scan: the scenario's first scan from the start pose.
  const planners::Scan scan = suites::FirstScan(scenario, scenario.seed);
  const int samples = args.quick ? 101 : 501;
  std::string medians;
  for (const planners::PlannerInfo& info : planners::AllPlanners()) {
    double us = 0.0;
    if (!suites::PlannerMedianMicros(scenario, info.name, scan, samples, 50, &us, &error)) {
      return BadInput(error);
    }
    f.planner_median_us.emplace_back(info.name, us);
    medians += " " + info.name + " " + std::to_string(us);
  }
  Note("planner_median_us" + medians);
  f.cpu_clock_floor_us = suites::CpuClockFloorMicros(args.quick ? 201 : 1001);
  Note("cpu_clock_floor_us " + std::to_string(f.cpu_clock_floor_us) +
       " (in every per-plan cpu_us of a run)");

  // Throughput: the same jobs on 1 thread and on `cores` threads; best of the tries (the
  // least disturbed by other work on the machine).
  const int cores = f.machine.cores;
  f.parallel_jobs = (args.quick ? 2 : 4) * cores;
  const int tries = args.quick ? 2 : 3;
  f.serial_wall_s = 0.0;
  f.parallel_wall_s = 0.0;
  for (int t = 0; t < tries; ++t) {
    const double s = suites::TimeParallelRuns(scenario, args.planner, scenario.seed,
                                              f.parallel_jobs, 1);
    const double p = suites::TimeParallelRuns(scenario, args.planner, scenario.seed,
                                              f.parallel_jobs, cores);
    if (t == 0 || s < f.serial_wall_s) f.serial_wall_s = s;
    if (t == 0 || p < f.parallel_wall_s) f.parallel_wall_s = p;
  }
  f.parallel_speedup = f.parallel_wall_s > 0.0 ? f.serial_wall_s / f.parallel_wall_s : 0.0;
  Note("parallel_speedup " + std::to_string(f.parallel_speedup));

  const std::string text = suites::ToJson(f).dump(2) + "\n";
  if (args.json == "-") {
    std::cout << text;
  } else if (!report::WriteFileAtomic(args.json, text, &error)) {
    return IoFailure(error);
  } else {
    std::cout << "bench: " << args.json << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddBenchCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Measure performance in this process: real_time_factor and overhead_ratio of one "
      "closed-loop run of paper_4_2_corridor (default settings, planner dep) against the bare "
      "Box2D physics steps of the same run, scan_ns_per_beam of the run's rays through Box2D's "
      "tree and through the grid caster, planner_median_us of every planner on a fixed "
      "360-beam scan, parallel_speedup of independent runs on all cores over one, peak_rss_mb "
      "of one run (fresh child process, no PNG). Prints JSON (see docs/performance.md).");
  cmd->add_flag("--quick", args->quick, "Fewer repetitions (5 runs, not 15): a few seconds on 2 cores");
  cmd->add_option("--json", args->json, "Write the JSON to FILE ('-' = stdout, the default)");
  cmd->add_option("--scenario", args->scenario,
                  "Scenario of the closed-loop runs (default scenarios/paper_4_2_corridor.yaml)");
  cmd->add_option("--planner", args->planner, "Planner of the closed-loop runs (default dep)");
  cmd->add_flag("--peak-rss-child", args->rss_child)->group("");  // internal
  cmd->callback([args, exit_code] { *exit_code = Bench(*args); });
}

}  // namespace depbench::apps
