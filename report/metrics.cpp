#include "report/metrics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace depbench::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Below this path length, metres, angle_over_length is reported as 0: a spin in place has no
// length to divide by, and a micrometre of physics jitter would turn it into 1e6 rad/m.
constexpr double kMinLengthForAngleOverLength = 1e-6;

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json ToJson(const CycleStats& s, bool with_p95) {
  nlohmann::json j;
  j["mean"] = Number(s.mean);
  j["median"] = Number(s.median);
  if (with_p95) j["p95"] = Number(s.p95);
  j["max"] = Number(s.max);
  return j;
}

}  // namespace

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = double(values.size() - 1) * std::clamp(q, 0.0, 1.0);
  const auto lo = std::size_t(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - double(lo)) * (values[hi] - values[lo]);
}

CycleStats Summarize(const std::vector<double>& values) {
  CycleStats s;
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / double(values.size());
  s.median = Percentile(values, 0.5);
  s.p95 = Percentile(values, 0.95);
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

double PeakRssMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmHWM:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    double kib = 0.0;
    if (fields >> kib) return kib / 1024.0;
    return 0.0;
  }
  return 0.0;
}

RunMetrics ComputeRunMetrics(const sim::Scenario& scenario, const sim::RunRecord& record,
                             const ShortestPathCache* cache, const DifficultyCache* difficulty) {
  RunMetrics m;
  m.time_s = record.sim_time_s;
  m.collisions = record.contacts.count;
  m.danger_distance_m = record.danger_distance_m;

  const std::vector<sim::TrajectorySample>& tr = record.trajectory;
  const std::size_t n = tr.size();
  for (std::size_t i = 1; i < n; ++i) {
    m.path_length_m += (tr[i].truth.position() - tr[i - 1].truth.position()).norm();
    m.heading_change_rad += std::abs(planners::WrapAngle(tr[i].truth.theta - tr[i - 1].truth.theta));
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 dx0 = tr[i].truth.position() - tr[i - 1].truth.position();
    const Vec2 dx1 = tr[i + 1].truth.position() - tr[i].truth.position();
    m.path_smoothness += (dx1 - dx0).squaredNorm();
  }
  double accel_sum = 0.0;
  int accel_count = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = tr[i].t - tr[i - 1].t;
    if (!(dt > 0.0)) continue;  // duplicate stamps carry no rate information
    accel_sum += std::abs(tr[i].v - tr[i - 1].v) / dt;
    ++accel_count;
  }
  m.velocity_smoothness = accel_count > 0 ? accel_sum / accel_count : 0.0;
  m.angle_over_length = m.path_length_m >= kMinLengthForAngleOverLength
                            ? m.heading_change_rad / m.path_length_m
                            : 0.0;
  for (const sim::TrajectorySample& s : tr) {
    m.max_abs_angular_velocity = std::max(m.max_abs_angular_velocity, std::abs(s.omega));
  }

  const ObstacleDistance field(scenario);
  if (n == 0) {
    // Nothing logged: the robot stood at its start pose.
    m.min_clearance_m = field.ToFootprint(scenario.start);
  } else {
    m.min_clearance_m = kInf;
    int in_danger = 0;
    std::size_t nearest = 0;
    for (const sim::TrajectorySample& s : tr) {
      const double c = field.ToFootprint(s.truth, &nearest);
      m.min_clearance_m = std::min(m.min_clearance_m, c);
      if (c <= record.danger_distance_m) ++in_danger;
    }
    m.time_in_danger_pct = 100.0 * in_danger / double(n);
    const sim::TrajectorySample& last = tr.back();
    m.odometry_error_m = (last.odom.position() - last.truth.position()).norm();
    m.odometry_heading_error_rad = std::abs(planners::WrapAngle(last.odom.theta - last.truth.theta));
  }

  for (std::size_t i = 1; i < record.cycles.size(); ++i) {
    const Vec2 d = record.cycles[i].output.target - record.cycles[i - 1].output.target;
    if (d.norm() > kTargetSwitchTolerance) ++m.target_switches;
  }

  m.movers = static_cast<int>(scenario.world.movers.size());
  if (m.movers > 0) {
    // A record read back without its movers.csv has no track: distances stay unknown.
    const int k_movers =
        record.mover_track.size() == n * static_cast<std::size_t>(record.mover_count) ? record.mover_count : 0;
    m.mover_danger_radius_m = kMoverDangerRadius;
    m.min_mover_distance_m = kInf;
    for (std::size_t i = 0; k_movers > 0 && i < n; ++i) {
      double nearest = kInf;
      for (int k = 0; k < k_movers; ++k) {
        nearest = std::min(nearest, record.mover_track[i * k_movers + k].distance);
      }
      m.min_mover_distance_m = std::min(m.min_mover_distance_m, nearest);
      if (i > 0 && nearest <= kMoverDangerRadius) m.time_near_movers_s += tr[i].t - tr[i - 1].t;
    }
    m.mover_collisions = static_cast<int>(record.contacts.movers.size());
    for (const sim::MoverContact& c : record.contacts.movers) m.mover_collisions_by_robot += c.robot_struck;
    auto per_km = [&](int count) {
      if (count == 0) return 0.0;
      return m.path_length_m > 0.0 ? count / (m.path_length_m / 1000.0) : kInf;
    };
    m.collisions_per_km = per_km(m.collisions);
    m.mover_collisions_per_km = per_km(m.mover_collisions);
  }

  std::string error;
  ShortestPath reference;
  const ShortestPathConfig path_config = cache ? cache->config() : ShortestPathConfig{};
  const bool have_path = cache ? cache->Path(scenario, &reference, &error)
                               : ComputeShortestPath(scenario, path_config, &reference, &error);
  // Bad geometry: no reference (as a disconnected map).
  m.shortest_path_m = have_path ? reference.length_m : kInf;
  const Vec2 goal = scenario.goal.position();
  const double tolerance = scenario.controller.goal_tolerance;
  m.shortest_path_to_tolerance_m = std::isfinite(m.shortest_path_m)
                                       ? LengthToFirstEntry(reference.points, goal, tolerance)
                                       : kInf;
  std::vector<Vec2> driven;
  driven.reserve(n);
  for (const sim::TrajectorySample& s : tr) driven.push_back(s.truth.position());
  m.path_length_to_tolerance_m = LengthToFirstEntry(driven, goal, tolerance);
  if (!std::isfinite(m.shortest_path_to_tolerance_m)) {
    m.path_efficiency = 0.0;
  } else {
    const double denom = std::max(m.path_length_to_tolerance_m, m.shortest_path_to_tolerance_m);
    m.path_efficiency = denom > 0.0 ? m.shortest_path_to_tolerance_m / denom : 1.0;
  }
  const bool success = record.outcome == sim::Outcome::kSuccess;
  m.spl = success ? m.path_efficiency : 0.0;
  const planners::RobotGeometry& g = scenario.robot.geometry;
  const double top_speed = scenario.robot.wheel_max_speed * g.wheel_radius;
  m.optimal_time_s = top_speed > 0.0 ? m.shortest_path_to_tolerance_m / top_speed : kInf;
  m.barn_score = BarnScore(success, m.time_s, m.optimal_time_s);
  if (difficulty && cache) {
    m.difficulty = difficulty->Get(scenario);
  } else {
    // Fails only where the shortest path failed too (bad bounds); the means then stay NaN.
    ComputeDifficulty(scenario, have_path ? reference.points : std::vector<Vec2>{}, path_config,
                      DifficultyConfig{}, &m.difficulty, nullptr);
  }
  return m;
}

double BarnScore(bool success, double time_s, double optimal_time_s) {
  if (!success || !std::isfinite(optimal_time_s) || !(optimal_time_s > 0.0)) return 0.0;
  return optimal_time_s / std::clamp(time_s, 2.0 * optimal_time_s, 8.0 * optimal_time_s);
}

std::vector<MoverApproach> ClosestApproaches(const sim::RunRecord& record) {
  const bool tracked = record.mover_track.size() ==
                       record.trajectory.size() * static_cast<std::size_t>(std::max(0, record.mover_count));
  const int k_movers = tracked ? record.mover_count : 0;
  std::vector<MoverApproach> out(static_cast<std::size_t>(std::max(0, record.mover_count)),
                                 MoverApproach{kInf, -1.0, 0});
  for (std::size_t i = 0; k_movers > 0 && i < record.trajectory.size(); ++i) {
    for (int k = 0; k < k_movers; ++k) {
      const double d = record.mover_track[i * k_movers + k].distance;
      MoverApproach& a = out[static_cast<std::size_t>(k)];
      if (d < a.distance_m) a = {d, record.trajectory[i].t, i};
    }
  }
  return out;
}

CpuMetrics ComputeCpuMetrics(const sim::Scenario& scenario, const sim::RunRecord& record) {
  CpuMetrics c;
  std::vector<double> wall, cpu, percent;
  wall.reserve(record.cycles.size());
  cpu.reserve(record.cycles.size());
  percent.reserve(record.cycles.size());
  // Planning period 1 / rate_hz s = 1e6 / rate_hz us, so percent = 100 cpu_us rate_hz / 1e6.
  const double rate = scenario.lidar.rate_hz;
  for (const sim::PlanCycle& cycle : record.cycles) {
    wall.push_back(cycle.wall_us);
    cpu.push_back(cycle.cpu_us);
    percent.push_back(rate > 0.0 ? cycle.cpu_us * rate * 1e-4 : 0.0);
  }
  c.planner_us = Summarize(wall);
  c.planner_cpu_us = Summarize(cpu);
  c.planner_cpu_percent = Summarize(percent);
  c.plan_cycles = int(record.cycles.size());
  c.peak_rss_mb = PeakRssMb();
  c.wall_s = record.wall_s;
  c.real_time_factor = record.wall_s > 0.0 ? record.sim_time_s / record.wall_s : 0.0;
  return c;
}

nlohmann::json ToJson(const RunMetrics& m) {
  nlohmann::json j;
  j["time_s"] = Number(m.time_s);
  j["path_length_m"] = Number(m.path_length_m);
  j["collisions"] = m.collisions;
  j["shortest_path_m"] = Number(m.shortest_path_m);
  j["shortest_path_to_tolerance_m"] = Number(m.shortest_path_to_tolerance_m);
  j["path_length_to_tolerance_m"] = Number(m.path_length_to_tolerance_m);
  j["path_efficiency"] = Number(m.path_efficiency);
  j["spl"] = Number(m.spl);
  j["optimal_time_s"] = Number(m.optimal_time_s);
  j["barn_score"] = Number(m.barn_score);
  j["min_clearance_m"] = Number(m.min_clearance_m);
  j["time_in_danger_pct"] = Number(m.time_in_danger_pct);
  j["danger_distance_m"] = Number(m.danger_distance_m);
  j["path_smoothness"] = Number(m.path_smoothness);
  j["velocity_smoothness"] = Number(m.velocity_smoothness);
  j["heading_change_rad"] = Number(m.heading_change_rad);
  j["angle_over_length"] = Number(m.angle_over_length);
  j["max_abs_angular_velocity"] = Number(m.max_abs_angular_velocity);
  j["target_switches"] = m.target_switches;
  j["odometry_error_m"] = Number(m.odometry_error_m);
  j["odometry_heading_error_rad"] = Number(m.odometry_heading_error_rad);
  if (m.movers > 0) {
    j["movers"] = m.movers;
    j["min_mover_distance_m"] = Number(m.min_mover_distance_m);
    j["time_near_movers_s"] = Number(m.time_near_movers_s);
    j["mover_danger_radius_m"] = Number(m.mover_danger_radius_m);
    j["mover_collisions"] = m.mover_collisions;
    j["mover_collisions_by_robot"] = m.mover_collisions_by_robot;
    j["collisions_per_km"] = Number(m.collisions_per_km);
    j["mover_collisions_per_km"] = Number(m.mover_collisions_per_km);
  }
  return j;
}

nlohmann::json ToJson(const CpuMetrics& c) {
  nlohmann::json j;
  j["planner_us"] = ToJson(c.planner_us, true);
  j["planner_cpu_us"] = ToJson(c.planner_cpu_us, true);
  j["planner_cpu_percent"] = ToJson(c.planner_cpu_percent, false);
  j["plan_cycles"] = c.plan_cycles;
  j["peak_rss_mb"] = Number(c.peak_rss_mb);
  j["wall_s"] = Number(c.wall_s);
  j["real_time_factor"] = Number(c.real_time_factor);
  return j;
}

}  // namespace depbench::report
