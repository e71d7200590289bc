// A run on disk: DIR/run.json (summary, metrics, config), DIR/trajectory.csv (every logged
// sample), DIR/cycles.json (every planning cycle with its diagnostics), DIR/scenario.yaml
// (the effective scenario, so a run can be redrawn or rerun from its folder alone).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "report/metrics.h"
#include "sim/run_record.h"
#include "sim/scenario.h"

namespace depbench::report {

/// run.json's contents. `cpu` may be null (suites compare runs without timing). "recovery"
/// and "guide" hold the two layers' modes and counts (docs/recovery.md, docs/guide.md). A run with a
/// collision has "first_contact": {"t": s, "point": [x, y] (world frame, m)}. A scenario with
/// moving obstacles adds "movers": one object per mover with its name, closest approach
/// ("min_distance_m", "closest_t_s") and contact episodes ("contacts": [{"t", "point",
/// "robot_speed_mps", "mover_speed_mps", "struck_by": "robot" | "mover"}]).
nlohmann::json RunToJson(const sim::Scenario& scenario, const sim::RunRecord& record,
                         const RunMetrics& metrics, const CpuMetrics* cpu);

/// trajectory.csv: header line, then one line per sample, fixed formatting.
std::string TrajectoryCsv(const sim::RunRecord& record);

/// movers.csv (runs with moving obstacles): "t,m0_x,m0_y,m0_distance,m1_x,...", one line per
/// trajectory sample, formatted as trajectory.csv.
std::string MoversCsv(const sim::RunRecord& record);

/// cycles.json: one object per planning cycle (time, pose, target, motion, speed cap or
/// velocity, the planner's diagnostics, timing).
nlohmann::json CyclesToJson(const sim::RunRecord& record);

/// A cycle's diagnostics: {"mode", "points": [{name, role, points, columns, values}],
/// "polylines": [{name, role, points, ends, values}], "polar": [{name, role, unit, origin,
/// angle_min, angle_increment, values}], "scalars": {name: value}}; empty layers left out.
nlohmann::json DiagnosticsToJson(const planners::Diagnostics& diagnostics);
planners::Diagnostics DiagnosticsFromJson(const nlohmann::json& json);

/// The trajectory_hash as 16 lowercase hex digits.
std::string HashHex(std::uint64_t hash);

struct RunFiles {
  bool trajectory_csv = true;
  bool cycles_json = true;
  bool scenario_yaml = true;
  /// A suite's label and robot name for the run (dep_paper, dep.jackal; "jackal"), written
  /// into run.json as "label" and "robot" when not empty, so a kept run names itself.
  std::string label;
  std::string robot;
};

/// Writes the run's files into `dir` (created if missing), each atomically.
bool WriteRunDirectory(const std::string& dir, const sim::Scenario& scenario,
                       const sim::RunRecord& record, const RunMetrics& metrics,
                       const CpuMetrics* cpu, const RunFiles& files, std::string* error);

/// Reads a run back from its run.json path (with trajectory.csv, cycles.json, scenario.yaml
/// and, with movers, movers.csv beside it) for redrawing. False with a message on failure.
bool ReadRunDirectory(const std::string& run_json_path, sim::Scenario* scenario,
                      sim::RunRecord* record, std::string* error);

}  // namespace depbench::report
