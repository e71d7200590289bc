// The one interface every local planner implements. Plain data in, a target point out;
// no Box2D and no I/O, so the same code can run on a robot's own computer.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "planners/geometry.h"
#include "planners/params.h"
#include "planners/robot_geometry.h"
#include "planners/scan.h"

namespace depbench::planners {

/// Everything a planning cycle may look at. References stay valid for the call only.
struct PlannerInput {
  const Scan& scan;             // latest complete scan, LiDAR frame
  const Pose2& pose;            // odometry pose of the robot frame (never ground truth)
  const Pose2& goal;            // goal pose in the odometry frame
  const RobotGeometry& robot;
  double time_s;                // simulated time of this call, seconds
};

/// How the controller should move toward the target.
enum class Motion {
  kTrack,          // PD position controller toward `target` (Eqs. (5)-(9))
  kRotateInPlace,  // V_com = 0: turn on the spot to face `target`
  kStop,           // both wheels to zero
};

struct PlannerOutput {
  /// Immediate target point in the odometry frame, metres.
  Vec2 target = Vec2::Zero();
  Motion motion = Motion::kTrack;
  /// Upper bound on forward speed in m/s; infinity means no cap beyond the controller's own.
  double speed_cap_mps = std::numeric_limits<double>::infinity();
  /// True when `target` is the goal itself (the controller may then orient at the goal).
  bool target_is_goal = false;
};

/// One candidate target scored by a cost function (DEP's Eq. (25)).
struct Candidate {
  Vec2 point = Vec2::Zero();  // odometry frame, metres
  double j_dist = 0.0;        // Eq. (26), dimensionless
  double j_angle = 0.0;       // Eq. (27), dimensionless, in [0, 1]
  double cost = 0.0;          // Eq. (25)
  bool is_goal = false;
  double j_visit = 0.0;       // DEP's trail term (ours, docs/dep.md), in [0, 1]; in cost
};

/// What one planning cycle saw and chose, for plots and debugging. Planners reuse the
/// vectors between cycles (clear, not free) so planning does not allocate once warm.
struct PlanDiagnostics {
  // DEP (Figs. 6-7): evasion points of every valid segment, odometry frame.
  std::vector<Vec2> evasion_left;
  std::vector<Vec2> evasion_right;
  std::vector<Candidate> candidates;
  bool goal_visible = false;
  // VPH: enlarged obstacle distance per beam (metres) and valleys as inclusive
  // [first, last] beam-index runs, counter-clockwise (may wrap past beam 0).
  std::vector<double> histogram;
  std::vector<std::pair<int, int>> valleys;
  std::vector<std::pair<int, int>> valleys_clipped;
  /// Chosen direction in the robot frame, radians (VPH), or the bearing of the target (DEP).
  double chosen_direction = 0.0;
  /// Short fixed reason for the choice, e.g. "goal", "evasion", "keep-last", "turn-widest".
  const char* mode = "";

  void Clear() {
    evasion_left.clear();
    evasion_right.clear();
    candidates.clear();
    goal_visible = false;
    histogram.clear();
    valleys.clear();
    valleys_clipped.clear();
    chosen_direction = 0.0;
    mode = "";
  }
};

class Planner {
 public:
  virtual ~Planner() = default;

  /// Sets parameters by name on top of the defaults. An unknown name or a value that fails
  /// the config's Validate() returns false with a message; the planner is unchanged then.
  virtual bool Configure(const ParamMap& params, std::string* error) = 0;

  /// The effective parameter values, for run.json's "config".
  virtual ParamMap Parameters() const = 0;

  /// Forgets all state from earlier cycles, so a rerun is identical.
  virtual void Reset() = 0;

  /// One planning cycle. Must return finite values whatever the input.
  virtual PlannerOutput Plan(const PlannerInput& input) = 0;

  /// What the last Plan() call saw and chose.
  virtual const PlanDiagnostics& diagnostics() const = 0;
};

}  // namespace depbench::planners
