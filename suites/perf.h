// Performance measurement shared by `depbench bench` and bench/*_bench.cpp (issue 7): the
// bare Box2D work a run cannot avoid, fixed planner inputs, and the figures' JSON.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "planners/scan.h"
#include "sim/run_record.h"
#include "sim/bare_world.h"
#include "sim/scenario.h"

namespace depbench::suites {

using sim::BareWorld;

/// The machine a measurement ran on.
struct MachineInfo {
  std::string cpu_model;  // "model name" of /proc/cpuinfo, "unknown" when absent
  int cores = 0;          // std::thread::hardware_concurrency()
  std::string kernel;     // uname: sysname release machine
  double load_1min = 0.0;  // /proc/loadavg when measured (other work on the machine)
};
MachineInfo ReadMachineInfo();

/// The first "model name" value of a /proc/cpuinfo text, trimmed; "unknown" when absent.
std::string CpuModelFromCpuinfo(std::string_view cpuinfo);

/// Median of `values` (mean of the two middle ones for an even count); 0 when empty.
double Median(std::vector<double> values);

/// What a run's bare work is: its physics steps and ray casts.
struct BareWorkload {
  std::int64_t steps = 0;
  std::int64_t rays = 0;
};

/// Steps and rays of `record`: record.steps steps; floor(sim_time * rate_hz * beams) rays
/// (rotating acquisition casts beams evenly in time; non-rotating casts whole scans).
BareWorkload WorkloadOf(const sim::Scenario& scenario, const sim::RunRecord& record);

/// Wall seconds of `load` on a fresh BareWorld: the body follows `record`'s trajectory (its
/// logged truth poses, linearly interpolated per step). With `rays`, load.rays rays cast by
/// that caster are spread evenly over the steps at the LiDAR's beam angles; without, the
/// bare work is the physics steps alone.
double TimeBareWork(const sim::Scenario& scenario, const sim::RunRecord& record,
                    const BareWorkload& load, std::optional<sim::LidarCaster> rays);

/// A square walled room holding `obstacles` random circles and boxes (0.3 to 0.8 m across,
/// as BuildClutter draws them) at one per 4 m^2, so the room's side grows as
/// sqrt(4 obstacles) m: the world of the scan-cost scaling table (docs/performance.md). The
/// start is at the room's centre; nothing checks that it is free (casts do not need it).
sim::Scenario ScalingWorld(int obstacles, std::uint64_t seed);

/// Nanoseconds per beam of `scans` scans of `beams` beams cast with `caster` in `scenario`
/// from random sensor poses (drawn from `seed`, outside every obstacle, before the clock
/// starts); the median over `repetitions` timed passes.
double ScanNanosPerBeam(const sim::Scenario& scenario, sim::LidarCaster caster, int beams,
                        int scans, int repetitions, std::uint64_t seed);

/// The first complete scan of `scenario` (seed `seed`) with the robot standing at the start:
/// a fixed, realistic planner input.
planners::Scan FirstScan(const sim::Scenario& scenario, std::uint64_t seed);

/// Median microseconds of one planner->Plan() call on `scan` (the start pose and goal of
/// `scenario`), over `samples` batches of `batch` calls after a warm-up of one batch.
/// False with a message when the planner does not exist.
bool PlannerMedianMicros(const sim::Scenario& scenario, const std::string& planner_name,
                         const planners::Scan& scan, int samples, int batch, double* median_us,
                         std::string* error);

/// Runs `jobs` RunEpisode calls of `planner_name` on `scenario` (seeds seed, seed + 1, ...)
/// spread over `threads` threads; returns wall seconds. `hashes` (optional) gets each
/// job's trajectory_hash in job order.
double TimeParallelRuns(const sim::Scenario& scenario, const std::string& planner_name,
                        std::uint64_t seed, int jobs, int threads,
                        std::vector<std::uint64_t>* hashes = nullptr);

/// Median of `samples` empty intervals of the thread CPU clock (two reads back to back),
/// microseconds: the floor every PlanCycle::cpu_us includes (docs/metrics.md, "Planner time").
double CpuClockFloorMicros(int samples);

/// VmHWM (peak resident set) of /proc/self/status as MiB, 0 when unreadable.
double ReadVmHwmMb();
/// VmRSS (resident set now) of /proc/self/status as MiB, 0 when unreadable.
double ReadVmRssMb();

/// Every figure of `depbench bench`.
struct BenchFigures {
  bool quick = false;
  std::string scenario;         // scenario name
  std::string planner;          // planner of the closed-loop runs
  int repetitions = 0;          // interleaved (run, bare) pairs
  double sim_time_s = 0.0;      // simulated seconds of one run
  std::int64_t steps = 0;       // physics steps of one run
  std::int64_t rays = 0;        // ray casts of one run
  double run_wall_s = 0.0;      // median wall seconds of one run
  double bare_wall_s = 0.0;     // median wall seconds of the bare work: the physics steps
  double bare_box2d_rays_wall_s = 0.0;  // ... steps plus the run's rays through Box2D's tree
  double bare_grid_rays_wall_s = 0.0;   // ... steps plus the run's rays through the grid
  double scan_ns_per_beam_box2d = 0.0;  // (steps + rays) - steps, per ray, Box2D's tree
  double scan_ns_per_beam_grid = 0.0;   // the same through the grid caster
  double overhead_ratio_box2d_rays = 0.0;  // run wall / (steps + Box2D rays): the old reference
  double scan320_ns_per_beam_box2d = 0.0;  // ScalingWorld(320): 360-beam scans, Box2D's tree
  double scan320_ns_per_beam_grid = 0.0;   // ... through the grid
  std::string caster;           // the caster of the measured runs
  double real_time_factor = 0.0;  // sim_time_s / run_wall_s
  double overhead_ratio = 0.0;    // median over the rounds of run wall / bare steps wall
  /// Median Plan() microseconds of every registered planner on the shared scan, in
  /// registry order.
  std::vector<std::pair<std::string, double>> planner_median_us;
  int parallel_jobs = 0;
  double serial_wall_s = 0.0;    // the jobs on 1 thread
  double parallel_wall_s = 0.0;  // the jobs on `cores` threads
  double parallel_speedup = 0.0;  // serial / parallel
  double peak_rss_mb = 0.0;       // one run in a fresh child process, PNGs off
  double baseline_rss_mb = 0.0;   // that child's VmRSS before the run: binary and libraries
  double cpu_clock_floor_us = 0.0;  // CpuClockFloorMicros: in every cpu_us of a run
  std::uint64_t trajectory_hash = 0;  // of the measured run (same in every repetition)
  MachineInfo machine;
};

/// The JSON printed by `depbench bench`: the keys at the top level
/// (real_time_factor, overhead_ratio, scan_ns_per_beam {box2d, grid},
/// scan_ns_per_beam_320_obstacles {box2d, grid}, planner_median_us {name: us},
/// parallel_speedup, cores, peak_rss_mb, machine {cpu, cores, kernel, load_1min}) and the raw
/// numbers under "detail".
nlohmann::json ToJson(const BenchFigures& figures);

}  // namespace depbench::suites
