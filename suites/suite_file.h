// Suite files: which scenarios (files and families), which planners (each under a label,
// optionally with its own parameters), how many trials, and what varies per trial. Loaded
// as strictly as scenario files: one line "file:line:column: key: what is wrong (allowed
// ...)". Every key is documented in docs/suites.md.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planners/config.h"
#include "planners/guide/guide_config.h"
#include "planners/recovery/recovery_config.h"
#include "sim/scenario.h"

namespace depbench::suites {

/// Longest `values` list of a family parameter: CheckSuite builds every value before the
/// first run, so the list bounds that work.
inline constexpr std::size_t kMaxSweepValues = 1000;

/// How one family parameter is chosen per trial.
struct ParamChoice {
  enum class Kind {
    kFixed,    // `width: 1.8`
    kUniform,  // `width: [1.6, 2.0]`: uniform in [lo, hi) per trial (integers: lo..hi inclusive)
    kValues,   // `width: {values: [1.6, 1.8, 2.0]}`: trial k takes values[k mod n] (a sweep)
  };
  Kind kind = Kind::kFixed;
  double lo = 0.0;  // the value when kFixed
  double hi = 0.0;
  std::vector<double> values;
};

struct SuiteScenario {
  /// Group name in results and folder name: [A-Za-z0-9_.-]+, unique within the suite.
  std::string name;
  /// "file:line:column" of the entry, for messages found later (building, jitter).
  std::string where;
  /// Exactly one of file (resolved against the suite file's folder) and family.
  std::string file;
  std::string family;
  /// Family parameters (family entries only).
  std::map<std::string, ParamChoice> params;
  /// Scenario overrides in `--set` form (key path, YAML value), applied in file order
  /// after the file is loaded or the family built.
  std::vector<std::pair<std::string, std::string>> settings;
  /// Trials of this scenario (the suite's `trials` unless the entry sets its own).
  int trials = 0;
  /// Family entries: trials in consecutive groups of this many share one world (the family's
  /// parameters and layout, drawn for group trial / seeds_per_world); each trial keeps its own
  /// run seed (noise) and jitter. 1: a world per trial. The suite's unless the entry sets it.
  int seeds_per_world = 1;
  /// The loaded file (file entries only), before settings.
  sim::Scenario loaded;
};

struct SuitePlanner {
  /// Label in results and folder name ([A-Za-z0-9_.-]+, unique); the planner name when absent.
  std::string label;
  /// Registry name (planners/registry.h).
  std::string planner;
  /// Parameter overrides on top of the planner's defaults and the scenario's.
  planners::ParamMap params;
  /// `recovery: none | turn | backup`: the recovery layer's mode for this label's runs
  /// (docs/recovery.md), overriding the scenario's recovery.mode; absent: the scenario's.
  std::optional<planners::recovery::RecoveryMode> recovery;
  /// `guide: none | grid`: the global guide's mode for this label's runs (docs/guide.md),
  /// overriding the scenario's guide.mode; absent: the scenario's.
  std::optional<planners::guide::GuideMode> guide;
  /// Index into Suite::robots of the robot this label drives; -1: each scenario's own robot.
  int robot = -1;
};

/// A robot of the suite's `robots` list: every planner label runs once per robot, as label
/// "<planner label>.<robot name>", on instances with the robot file applied.
struct SuiteRobot {
  /// Names the robot in labels: [A-Za-z0-9_.-]+, unique; the file's stem when absent.
  std::string name;
  /// The robot file, resolved against the suite file's folder, absolute.
  std::string file;
  /// "file:line:column" of the entry, for messages found later.
  std::string where;
};

/// What changes from trial to trial besides the run seed (which always changes and seeds the
/// sensor and odometry noise). Amplitudes: each value is drawn uniformly in [-a, a].
struct SuiteVariation {
  double start_x = 0.0;      // m
  double start_y = 0.0;      // m
  double start_theta = 0.0;  // rad
  /// Every obstacle (its centre, or every point of a wall or polygon) shifted by one
  /// draw per obstacle.
  double obstacle_x = 0.0;   // m
  double obstacle_y = 0.0;   // m
  /// Moving obstacles: each one's phase (waypoint and velocity motions) gains a draw in
  /// [0, mover_phase] s, and all its speeds (a pedestrian's desired speed, a velocity) are
  /// scaled by one draw in [1 - mover_speed, 1 + mover_speed], mover_speed < 1.
  double mover_phase = 0.0;  // s
  double mover_speed = 0.0;  // relative
  /// false: LiDAR range noise and dropout set to 0 for every trial. true: the scenario's.
  bool sensor_noise = true;
  /// false: encoder tick noise set to 0. true: the scenario's.
  bool odometry_noise = true;
};

/// Wall-clock budget per run, s, of `suite` and `run` unless set: 300 s is 100x a typical
/// run (seconds to a minute of wall time), so only a hang or a runaway reaches it.
inline constexpr double kDefaultWallBudgetS = 300.0;

struct Suite {
  /// Names the default output folder out/suites/<name>: a safe file name.
  std::string name;
  /// The suite file (messages only) and its folder (scenario files are relative to it).
  std::string source;
  std::string base_dir;
  /// Suite seed: every run seed is mixed from it, the scenario name and the trial index.
  std::uint64_t seed = 1;
  /// Trials per scenario unless a scenario entry says otherwise.
  int trials = 10;
  /// SuiteScenario::seeds_per_world unless a family entry says otherwise.
  int seeds_per_world = 1;
  /// Wall-clock budget per run, s (sim::RunOptions::wall_budget_s); over it the run is an
  /// "error" and the suite goes on. 0: none.
  double wall_budget_s = kDefaultWallBudgetS;
  std::vector<SuiteScenario> scenarios;
  /// Planner labels; with `robots`, one per planner entry and robot.
  std::vector<SuitePlanner> planners;
  /// The `robots` list (robots/README.md); empty: every scenario runs with its own robot.
  std::vector<SuiteRobot> robots;
  SuiteVariation vary;
};

/// `path` as a YAML double-quoted scalar, for ApplySetting (a path may hold ": " or "#").
std::string QuotedPath(const std::string& path);

/// Reads, parses and checks a suite file: syntax, keys, types, ranges, scenario files
/// (loaded), planner names and parameters (configured once). On failure: false, one line.
bool LoadSuiteFile(const std::string& path, Suite* suite, std::string* error);

/// The same for text; `source` names it in messages, `base_dir` resolves scenario files.
bool LoadSuiteString(std::string_view text, const std::string& source, const std::string& base_dir,
                     Suite* suite, std::string* error);

}  // namespace depbench::suites
