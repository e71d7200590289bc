// What one closed-loop run produced: the Summary of STYLE.md 10. report/ turns it into
// metrics, JSON and pictures; nothing in here is Box2D.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planners/planner.h"
#include "sim/simulation.h"

namespace depbench::sim {

enum class Outcome { kSuccess, kCollision, kTimeout, kStuck, kError };

/// "success", "collision", "timeout", "stuck", "error".
const char* ToString(Outcome outcome);

/// One logged instant (at RunOptions::log_rate_hz).
struct TrajectorySample {
  double t = 0.0;          // s
  Pose2 truth;             // world frame
  Pose2 odom;              // odometry frame (= world frame at t = 0)
  WheelState wheels;       // rad/s
  Vec2 target = Vec2::Zero();  // current planner target, odometry frame
  double v = 0.0;          // true forward speed, m/s
  double omega = 0.0;      // true yaw rate, rad/s
  double clearance = 0.0;  // m, body to nearest obstacle (capped at the search radius)
};

/// One planning call.
struct PlanCycle {
  double t = 0.0;  // s
  Pose2 odom;      // pose the planner was given
  planners::PlannerOutput output;
  planners::PlanDiagnostics diagnostics;  // empty unless RunOptions::record_diagnostics
  double wall_us = 0.0;  // wall-clock time of Plan(), microseconds (timing: never hashed)
  double cpu_us = 0.0;   // thread CPU time of Plan(), microseconds (timing: never hashed)
};

struct RunOptions {
  /// Trajectory logging rate, Hz. 50 Hz: the controller's rate, fine enough for path
  /// length and smoothness metrics, 4x less data than logging every physics step.
  double log_rate_hz = 50.0;
  /// Keep every cycle's diagnostics (evasion points, candidates, histograms) in memory.
  bool record_diagnostics = true;
  /// Clearance at or below which time counts as "in danger", metres (MRPB's d_safe).
  /// Not in the paper; 0.10 m.
  double danger_distance = 0.10;
  /// Radius of the broad-phase query for clearance, metres. Clearance above it is reported
  /// as this value: 2 m is d_max, the distance DEP looks at.
  double clearance_search = 2.0;
  /// Wall-clock budget for one run in seconds; 0 = none. Over budget: outcome "error".
  double wall_budget_s = 0.0;
};

struct RunRecord {
  std::string scenario;       // scenario name
  std::string planner;        // registry name, e.g. "dep"
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kError;
  std::string message;        // why it ended, one line
  double sim_time_s = 0.0;    // simulated time at the end
  std::int64_t steps = 0;     // physics steps
  planners::ParamMap planner_params;  // effective planner parameters
  std::vector<TrajectorySample> trajectory;
  std::vector<PlanCycle> cycles;
  ContactStats contacts;
  double min_clearance_m = 0.0;    // over every physics step
  double time_in_danger_s = 0.0;   // physics steps with clearance <= danger_distance, times dt
  double danger_distance_m = 0.0;  // the d_safe used
  /// FNV-1a over the bit patterns of every logged sample's true and odometry pose and the
  /// final simulation state hash: same scenario + seed + binary = same value.
  std::uint64_t trajectory_hash = 0;
  double wall_s = 0.0;  // timing: never hashed
};

}  // namespace depbench::sim
