// The numbers a run is judged by (issue 5): RunMetrics are deterministic (same binary,
// scenario and seed = same values) and go under run.json's "metrics"; CpuMetrics are timing,
// machine-dependent, under "cpu", never hashed nor gated. Every formula, unit, source and edge
// case is in docs/metrics.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/difficulty.h"
#include "report/shortest_path.h"
#include "sim/run_record.h"
#include "sim/scenario.h"

namespace depbench::report {

/// Two chosen targets of consecutive planning cycles farther apart than this, metres, count as
/// a target switch. 0.10 m: above the jitter of one evasion point between scans (LiDAR noise
/// 0.002 m + 1 % at d_max = 2 m, 3 sigma about 6 cm) and the drift of a robot-relative target
/// in one scan period (0.23 m/s / 5.5 Hz = 4 cm), below DEP's eps = 0.35 m that separates
/// distinct evasion points.
inline constexpr double kTargetSwitchTolerance = 0.10;

/// Distance from the robot's body to a moving obstacle at or below which time counts as
/// "near a mover", metres: 0.45 m, where Hall's intimate distance ends (E. T. Hall, "The
/// Hidden Dimension", 1966); a person walking at 1.34 m/s covers it in a third of a second.
inline constexpr double kMoverDangerRadius = 0.45;

struct RunMetrics {
  /// Simulated time at the end of the run, s (RunRecord::sim_time_s).
  double time_s = 0.0;
  /// Sum of the distances between consecutive logged true positions (axle centre), m.
  double path_length_m = 0.0;
  /// Separate robot-obstacle contacts (RunRecord::contacts.count).
  int collisions = 0;
  /// Shortest collision-free start-goal path for the inflated robot, m; +inf when
  /// disconnected or not computable (written as null).
  double shortest_path_m = 0.0;
  /// The shortest path's length up to where it first comes within the goal tolerance
  /// (controller.goal_tolerance) of the goal, m: l_tol; +inf when disconnected (null).
  double shortest_path_to_tolerance_m = 0.0;
  /// The run's path length up to where it first came within the goal tolerance of the goal
  /// (the whole path when it never did), m: L_tol.
  double path_length_to_tolerance_m = 0.0;
  /// l_tol / max(L_tol, l_tol), in [0, 1] (SPL without the success factor), both lengths up to
  /// the goal tolerance, where a run ends. 1 when both are 0; 0 when l_tol is not finite.
  double path_efficiency = 0.0;
  /// path_efficiency for a successful run, 0 otherwise: Anderson et al.'s per-episode SPL
  /// term, whose mean over trials is SPL. path_efficiency alone rewards a run that stopped
  /// early (a robot that barely moved scores 1), so suites should average this one.
  double spl = 0.0;
  /// l_tol at the robot's top speed (wheel_max_speed * wheel_radius), s: BARN's optimal time
  /// t_opt; +inf when disconnected (null).
  double optimal_time_s = 0.0;
  /// BARN's score S * t_opt / clip(time_s, 2 t_opt, 8 t_opt), in [0, 0.5]; 0 for a failed run
  /// or a disconnected map. Its mean over trials is the benchmark's score.
  double barn_score = 0.0;
  /// Minimum over the logged samples of the exact body-polygon-to-obstacle distance, m;
  /// +inf in a world without obstacles (written as null).
  double min_clearance_m = 0.0;
  /// Share of logged samples with clearance <= danger_distance_m, percent.
  double time_in_danger_pct = 0.0;
  /// The d_safe used (RunRecord::danger_distance_m), m.
  double danger_distance_m = 0.0;
  /// sum_i ||dx_{i+1} - dx_i||^2 with dx_i = x_{i+1} - x_i over logged positions, m^2 (MRPB 1.0).
  double path_smoothness = 0.0;
  /// mean_i |v_{i+1} - v_i| / (t_{i+1} - t_i) over logged forward speeds, m/s^2 (MRPB 1.0).
  double velocity_smoothness = 0.0;
  /// Sum of |wrapped yaw change| between logged samples, rad.
  double heading_change_rad = 0.0;
  /// heading_change_rad / path_length_m, rad/m (Bench-MR); 0 when the path length is 0.
  double angle_over_length = 0.0;
  /// max |omega| over logged samples, rad/s.
  double max_abs_angular_velocity = 0.0;
  /// Planning cycles whose target moved more than kTargetSwitchTolerance from the previous one.
  int target_switches = 0;
  /// |odometry position - true position| at the last logged sample, m.
  double odometry_error_m = 0.0;
  /// |wrap(odometry yaw - true yaw)| at the last logged sample, rad.
  double odometry_heading_error_rad = 0.0;
  /// How hard the world is (Perille et al. 2020), a property of the scenario, not of the
  /// run: run.json writes it as its own "difficulty" block, not under "metrics".
  Difficulty difficulty;

  // Moving obstacles (docs/metrics.md, "Moving obstacles"); in the JSON only when the
  // scenario has movers.
  /// Number of moving obstacles in the scenario.
  int movers = 0;
  /// min over logged samples and movers of the body-to-outline distance, m; +inf (null)
  /// when nothing was logged.
  double min_mover_distance_m = 0.0;
  /// Sum of t_i - t_{i-1} over logged samples i >= 1 whose nearest mover is within
  /// mover_danger_radius_m, s.
  double time_near_movers_s = 0.0;
  /// The radius used (kMoverDangerRadius), m.
  double mover_danger_radius_m = 0.0;
  /// Contact episodes with movers (RunRecord::contacts.movers), and those the robot drove into.
  int mover_collisions = 0;
  int mover_collisions_by_robot = 0;
  /// Collisions (every contact episode) and mover collisions per kilometre of path:
  /// n / (path_length_m / 1000); 0 when n = 0; +inf (null) when n > 0 over a path of 0 m.
  double collisions_per_km = 0.0;
  double mover_collisions_per_km = 0.0;
};

/// The robot's closest approach to one moving obstacle over the logged samples.
struct MoverApproach {
  double distance_m = 0.0;  // min over samples of the body-to-outline distance; +inf: none
  double t_s = -1.0;        // time of the first sample at that distance; -1: none
  std::size_t sample = 0;   // its index in RunRecord::trajectory
};

/// One per mover (RunRecord::mover_count), in scenario order.
std::vector<MoverApproach> ClosestApproaches(const sim::RunRecord& record);

/// Summary of a per-cycle quantity. Percentiles by linear interpolation between order
/// statistics (Hyndman-Fan type 7, numpy's default); all 0 when there are no cycles.
struct CycleStats {
  double mean = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

struct CpuMetrics {
  /// Plan() wall-clock time per call, microseconds (PlanCycle::wall_us).
  CycleStats planner_us;
  /// Plan() thread CPU time per call, microseconds (PlanCycle::cpu_us).
  CycleStats planner_cpu_us;
  /// 100 * cpu_us / planning period, percent, with the period 1 / lidar.rate_hz (DEP and VPH
  /// plan once per scan): the analogue of the paper's Table 1. JSON: mean, median, max only.
  CycleStats planner_cpu_percent;
  /// Planning calls in the run.
  int plan_cycles = 0;
  /// Peak resident set of the whole process when computed, MiB (PeakRssMb()).
  double peak_rss_mb = 0.0;
  /// Wall-clock duration of the run, s (RunRecord::wall_s).
  double wall_s = 0.0;
  /// Simulated seconds per wall second; 0 when wall_s is 0.
  double real_time_factor = 0.0;
};

/// BARN's score of one run: success * t_opt / clip(t, 2 t_opt, 8 t_opt) (s, s). 0 when not a
/// success or when t_opt is not finite and > 0.
double BarnScore(bool success, double time_s, double optimal_time_s);

/// Metrics of one run. `cache` (optional) memoises the shortest path across trials, and
/// `difficulty` (optional, built over the same `cache`) the world's difficulty.
RunMetrics ComputeRunMetrics(const sim::Scenario& scenario, const sim::RunRecord& record,
                             const ShortestPathCache* cache = nullptr,
                             const DifficultyCache* difficulty = nullptr);

CpuMetrics ComputeCpuMetrics(const sim::Scenario& scenario, const sim::RunRecord& record);

/// Keys as in issue 5; non-finite values are written as null.
nlohmann::json ToJson(const RunMetrics& metrics);
nlohmann::json ToJson(const CpuMetrics& metrics);

/// The q-quantile (q in [0, 1]) of `values` by linear interpolation between order statistics:
/// h = (n - 1) q, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]) (type 7).
/// NaN when `values` is empty.
double Percentile(std::vector<double> values, double q);

/// Mean, median, 95th percentile and maximum of `values`; all 0 when empty.
CycleStats Summarize(const std::vector<double>& values);

/// Peak resident set size of this process in MiB (VmHWM of /proc/self/status, kB / 1024);
/// 0 when the file cannot be read (not Linux).
double PeakRssMb();

}  // namespace depbench::report
