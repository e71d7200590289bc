#include "planners/dep/dep.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "planners/dep/dep_steps.h"
#include "planners/error.h"
#include "planners/footprint.h"

namespace depbench::planners {
namespace {

using F = FieldSource;
constexpr double kPi = std::numbers::pi;

// Ranges: what is physically meaningful for an indoor robot with a 12 m LiDAR, wide enough
// for every ablation in docs/results.md.
const std::array<Field<DepConfig>, 31> kDepFields = {{
    DoubleField<DepConfig, &DepConfig::d_max>("d_max", "m", 0.1, 12.0, F::kPaper,
        "detection radius d_max of Eq. (14), from the LiDAR"),
    DoubleField<DepConfig, &DepConfig::eps>("eps", "m", 0.0, 2.0, F::kPaper,
        "safety distance eps of Eqs. (17), (19)"),
    DoubleField<DepConfig, &DepConfig::w_dist>("w_dist", "", 0.0, 100.0, F::kPaper,
        "weight of J_dist_norm, Eq. (25)"),
    DoubleField<DepConfig, &DepConfig::w_angle>("w_angle", "", 0.0, 100.0, F::kPaper,
        "weight of J_angle_norm, Eq. (25)"),
    DoubleField<DepConfig, &DepConfig::delta_max>("delta_max", "rad", 0.0, kPi / 2.0, F::kOurs,
        "clustering gap Delta_max of Eq. (15)"),
    DoubleField<DepConfig, &DepConfig::rotate_in_place_angle>("rotate_in_place_angle", "rad",
        0.01, kPi, F::kOurs, "turn on the spot for targets further off the heading (pi: only in the fallback)"),
    DoubleField<DepConfig, &DepConfig::goal_reached_radius>("goal_reached_radius", "m", 0.0, 10.0,
        F::kOurs, "within this distance of the goal, target the goal whatever the scan shows"),
    DoubleField<DepConfig, &DepConfig::align_angle>("align_angle", "rad", 0.01, kPi, F::kOurs,
        "turning on the spot ends once the target is this close to the heading"),
    DoubleField<DepConfig, &DepConfig::reach_margin>("reach_margin", "m", -1.0, 2.0, F::kOurs,
        "reachability: the axle-to-point line clears returns by half width + this (negative: off, the paper)"),
    DoubleField<DepConfig, &DepConfig::reach_max_scale>("reach_max_scale", "", 1.0, 10.0,
        F::kOurs, "unreachable evasion points move out up to this multiple of d_int (1: drop only)"),
    BoolField<DepConfig, &DepConfig::gap_middle>("gap_middle", F::kOurs,
        "the middle of each valid gap under pi is a candidate too (needs reach_margin >= 0)"),
    BoolField<DepConfig, &DepConfig::goal_line_of_sight>("goal_line_of_sight", F::kOurs,
        "the goal's corridor (Sec. 3.5 b) is tested against every return (false: collision points only, the paper)"),
    DoubleField<DepConfig, &DepConfig::commit_bonus>("commit_bonus", "", 0.0, 10.0, F::kOurs,
        "cost discount of the last evasion target (commitment; 0: off, the paper)"),
    DoubleField<DepConfig, &DepConfig::commit_radius>("commit_radius", "m", 0.0, 10.0, F::kOurs,
        "the last evasion target stays a candidate until the axle is this close"),
    DoubleField<DepConfig, &DepConfig::visit_weight>("visit_weight", "", 0.0, 100.0, F::kOurs,
        "weight of J_visit, 1 for evasion points within visit_radius of the trail (0: off, the paper)"),
    DoubleField<DepConfig, &DepConfig::visit_radius>("visit_radius", "m", 0.01, 10.0, F::kOurs,
        "trail disc radius of J_visit"),
    DoubleField<DepConfig, &DepConfig::visit_cap>("visit_cap", "", 1.0, 100.0, F::kOurs,
        "J_visit of a visited point: passes through its disc, at least 1, at most this (1: any visit costs 1)"),
    DoubleField<DepConfig, &DepConfig::dwell_time>("dwell_time", "s", 0.0, 1000.0, F::kOurs,
        "staying this long near its last trail point records the robot there again (0: off)"),
    DoubleField<DepConfig, &DepConfig::brake_time>("brake_time", "s", 0.0, 10.0, F::kOurs,
        "tracking, forward speed <= the body's free straight sweep ahead / this (0: off)"),
    BoolField<DepConfig, &DepConfig::stop_before_turn>("stop_before_turn", F::kOurs,
        "a turn on the spot starts only once odometry's speed is under 0.02 m/s (false: turn at once)"),
    DoubleField<DepConfig, &DepConfig::turn_keep_distance>("turn_keep_distance", "m", 0.0, 5.0,
        F::kOurs, "after a turn on the spot, its target is kept for this much travel while the way stays free (0: at once re-chosen)"),
    DoubleField<DepConfig, &DepConfig::eps_floor>("eps_floor", "m", 0.0, 2.0, F::kOurs,
        "footprint passability: with no new-ground candidate, eps is lowered to this floor (>= eps: off, the paper)"),
    BoolField<DepConfig, &DepConfig::turn_free_way>("turn_free_way", F::kOurs,
        "a turn on the spot blocked the shorter way goes the long way round when that sweep is free"),
    BoolField<DepConfig, &DepConfig::half_plane_gaps>("half_plane_gaps", F::kOurs,
        "a segment of gamma >= pi is valid whatever its chord (false: Eq. (18) alone, the paper)"),
    BoolField<DepConfig, &DepConfig::keep_last>("keep_last", F::kOurs,
        "with no candidate, keep the last target while the way to it is free"),
    BoolField<DepConfig, &DepConfig::fallback_turn>("fallback_turn", F::kOurs,
        "with no candidate, turn toward the widest opening (false: stop and report no admissible motion)"),
    DoubleField<DepConfig, &DepConfig::dead_end_weight>("dead_end_weight", "", 0.0, 100.0,
        F::kOurs, "cost added to evasion points inside a dead end (where a turn was blocked both ways; 0: off)"),
    DoubleField<DepConfig, &DepConfig::dead_end_radius>("dead_end_radius", "m", 0.01, 10.0,
        F::kOurs, "radius of a dead end's disc, round the middle of the body's front edge"),
    DoubleField<DepConfig, &DepConfig::backout_distance>("backout_distance", "m", 0.0, 5.0,
        F::kOurs, "blocked both ways, reverse straight back this far while the swept area is free (0: stop)"),
    DoubleField<DepConfig, &DepConfig::backout_speed>("backout_speed", "m/s", 0.01, 1.0,
        F::kOurs, "reversing speed of backing out"),
    DoubleField<DepConfig, &DepConfig::progress_slack>("progress_slack", "m", -1.0, 100.0,
        F::kOurs, "evasion points this much farther from the goal than the axle has ever been count as visited (negative: off)"),
}};

}  // namespace

std::span<const Field<DepConfig>> DepFields() { return kDepFields; }

bool DepConfig::Validate(std::string* error) const {
  if (!CheckFields(DepFields(), *this, error)) return false;
  if (w_dist == 0.0 && w_angle == 0.0) {
    return Fail(error, "w_angle: must be > 0 when w_dist is 0 (both 0 leaves no cost)");
  }
  if (align_angle > rotate_in_place_angle) {
    return Fail(error, "align_angle: must be at most rotate_in_place_angle");
  }
  return true;
}

double DepCMin(const DepConfig& config, const RobotGeometry& robot) {
  return robot.width + 2.0 * config.eps;  // Eq. (17); L is the body width (NOTES.md)
}

double DepCMin(double eps, const RobotGeometry& robot) { return robot.width + 2.0 * eps; }

int DepEpsLevels(const DepConfig& config, double* levels) {
  constexpr double kStep = 0.05;  // m: a tenth of the body's half-width per level
  int n = 0;
  levels[n++] = config.eps;
  while (n < kMaxEpsLevels && levels[n - 1] > config.eps_floor + 1e-9) {
    levels[n] = std::max(config.eps_floor, config.eps - kStep * n);
    ++n;
  }
  return n;
}

double DepLateralOffset(const DepConfig& config, const RobotGeometry& robot) {
  return robot.half_width() + config.eps;  // d_IntPoint, Sec. 3.4
}

namespace {

using dep::Candidate;
using dep::Obstacle;
using dep::Segment;

class DepPlanner final : public Planner {
 public:
  using Config = DepConfig;
  static std::span<const Field<DepConfig>> Fields() { return DepFields(); }

  explicit DepPlanner(const DepConfig& config) : config_(config) {
    // The layers exist from the start, so a cycle only refills them.
    diagnostics_.Points("evasion_left", Role::kEvasionLeft);
    diagnostics_.Points("evasion_right", Role::kEvasionRight);
    diagnostics_.Points("candidates", Role::kCandidate).columns = {"j_dist", "j_angle", "j_visit",
                                                                   "cost", "is_goal"};
    Reserve();
  }

  void Reset() override {
    has_last_target_ = false;
    last_target_ = Vec2::Zero();
    last_turn_threshold_ = 0.0;
    rotating_ = false;
    turning_ = false;
    after_turn_ = false;
    turn_end_ = Vec2::Zero();
    turn_way_ = 0;
    rings_fresh_ = false;
    last_is_goal_ = false;
    trail_.clear();
    last_recorded_time_ = 0.0;
    trail_next_ = 0;
    path_length_ = 0.0;
    dead_ends_.clear();
    best_goal_distance_ = std::numeric_limits<double>::infinity();
    backing_ = false;
    blocked_ = false;
    diagnostics_.Clear();
    Reserve();
  }

  PlannerOutput Plan(const PlannerInput& in) override;
  // The six steps and our additions, one cycle (Plan adds dead ends and backing out). `in`
  // here and below is Plan's input in the full-circle layout (FullCircleInput).
  PlannerOutput PlanCycle(const PlannerInput& in);
  // Steps 3-4 (Eqs. (16)-(23)) with the given C_min and d_IntPoint: segments_, the evasion
  // layers and the evasion candidates (appended to candidates_).
  void CollectEvasionCandidates(const PlannerInput& in, const Pose2& lidar,
                                const dep::TurnLimits& turns, double c_min, double d_int);

  const Diagnostics& diagnostics() const override { return diagnostics_; }

 private:
  PointLayer& evasion_left() { return diagnostics_.points[0]; }
  PointLayer& evasion_right() { return diagnostics_.points[1]; }
  // The candidates of this cycle, scored (Eq. (25)), into the "candidates" layer at the end.
  void PublishCandidates() {
    PointLayer& layer = diagnostics_.points[2];
    for (const Candidate& c : candidates_) {
      layer.Add(c.point, {c.j_dist, c.j_angle, c.j_visit, c.cost, c.is_goal ? 1.0 : 0.0});
    }
  }

  void Reserve() {
    // Enough for a 1080-beam scan and 64 obstacles; a larger scan grows them once.
    collision_.reserve(1080);
    returns_.reserve(1080);
    rings_.Reserve(1080);
    obstacles_.reserve(64);
    segments_.reserve(64);
    evasion_left().points.reserve(64);
    evasion_right().points.reserve(64);
    candidates_.reserve(129);
    diagnostics_.points[2].points.reserve(129);
    diagnostics_.points[2].values.reserve(129 * 5);
    trail_.reserve(kTrailCapacity);
    near_trail_.reserve(kTrailCapacity);
    dead_ends_.reserve(kDeadEndCapacity);
    body_points_.reserve(1080);
  }

  // Ours (docs/dep.md, "Dead ends", "Backing out"): where turns were blocked both ways, in
  // the odometry frame, and how often DEP was blocked there. A ring of kDeadEndCapacity.
  struct DeadEnd {
    Vec2 centre;
    int hits;
  };
  static constexpr std::size_t kDeadEndCapacity = 64;
  // J_dead of `point`: 1 inside a dead end's disc, else 0.
  double DeadEndCost(const Vec2& point) const {
    const double r2 = config_.dead_end_radius * config_.dead_end_radius;
    for (const DeadEnd& d : dead_ends_) {
      if ((point - d.centre).squaredNorm() < r2) return 1.0;
    }
    return 0.0;
  }
  // Marks (or counts again) the dead end ahead of the body; returns its hit count.
  int MarkDeadEnd(const Pose2& pose, const RobotGeometry& robot);
  // One cycle of backing out; false when it is over (far enough, or the rear is not free).
  bool BackOut(const PlannerInput& in, PlannerOutput* out);
  // body_points_: every return of `in`'s (full-circle) scan in the robot frame; from the
  // rings' points when this cycle built them (the same bits, dep::BodyPoints).
  void BuildBodyPoints(const PlannerInput& in);
  // Ours (docs/dep.md, "Braking"): caps a tracking output's speed by the free straight sweep
  // ahead of the body.
  PlannerOutput Brake(const PlannerInput& in, PlannerOutput out);
  static constexpr double kBrakeMargin = 0.05;  // m, as backing out's

  // Ours (docs/dep.md, "Trail memory"): where the axle has been, in the odometry frame, with
  // the path length at which each point was recorded. A ring: past kTrailCapacity points
  // (about 2 km at the default 0.5 m spacing) the oldest are forgotten.
  struct TrailPoint {
    Vec2 position;
    double path_length;
  };
  static constexpr std::size_t kTrailCapacity = 4096;
  void RecordTrail(const Vec2& position, double time_s);
  // J_visit of `point`: 0 off the trail, else the passes through its disc in [1, visit_cap].
  double VisitCost(const Vec2& point) const;
  // Adds the trail term to a scored evasion point.
  Candidate WithVisit(Candidate c) const {
    if (config_.visit_weight > 0.0 && !c.is_goal) {
      c.j_visit = VisitCost(c.point);
      if (config_.progress_slack >= 0.0 &&
          (goal_ - c.point).norm() > best_goal_distance_ + config_.progress_slack) {
        // Behind the best progress: no new ground (docs/dep.md, "Progress").
        c.j_visit = std::max(c.j_visit, 1.0);
      }
      c.cost += config_.visit_weight * c.j_visit;
    }
    if (config_.dead_end_weight > 0.0 && !c.is_goal && !dead_ends_.empty()) {
      c.j_dead = DeadEndCost(c.point);
      c.cost += config_.dead_end_weight * c.j_dead;
    }
    return c;
  }

  // Sets target, bearing, motion and remembers the target for "keep-last". Turning on the
  // spot starts beyond `turn_threshold` and ends within align_angle (hysteresis).
  PlannerOutput Emit(const PlannerInput& in, const Vec2& target, bool is_goal, const char* mode,
                     double turn_threshold);

  // Ours (docs/dep.md, "Blocked fallback turn", "Turning the free way"): with the
  // reachability test on, a turn on the spot is checked against the body's exact sweep (not
  // inflated). Blocked the shorter way, it goes the long way round when that is free
  // (turn_free_way), sticking to the way it chose while the turn lasts; blocked both ways,
  // or a fallback turn without turn_free_way, it becomes a stop (mode "blocked-turn") and
  // the output says no admissible motion is left.
  PlannerOutput SteerTurn(const PlannerInput& in, PlannerOutput out, bool fallback) {
    if (out.motion != Motion::kRotateInPlace) {
      turn_way_ = 0;
      return out;
    }
    if (config_.reach_margin < 0.0 || !rings_fresh_) return out;
    const Vec2 d = out.target - in.pose.position();
    const double turn = WrapAngle(std::atan2(d.y(), d.x()) - in.pose.theta);
    dep::TurnLimits limits = dep::ComputeTurnLimits(
        rings_.Within(dep::TurnReach(in.robot, 0.0)), dep::LidarPose(in.pose, in.robot), in.pose,
        in.robot, 0.0);
    if (config_.turn_free_way) limits.long_way_min = 0.0;
    const int way = limits.Way(turn, turn_way_);
    const int short_way = turn >= 0.0 ? +1 : -1;
    if (way == short_way) {
      turn_way_ = way;
      return out;
    }
    if (way != 0 && config_.turn_free_way) {
      turn_way_ = way;
      if (way != short_way) {
        // The controller turns the shorter way toward its target: give it one a quarter
        // turn ahead the chosen way (what is left of the long way is more than pi).
        const double a = in.pose.theta + way * std::numbers::pi / 2.0;
        out.target = in.pose.position() + Vec2(std::cos(a), std::sin(a));
        diagnostics_.SetScalar("turn_way", way);
      }
      return out;
    }
    if (!fallback && way != 0) return out;
    out.motion = Motion::kStop;
    out.no_admissible_motion = true;
    rotating_ = false;
    turn_way_ = 0;
    blocked_ = true;
    diagnostics_.mode = "blocked-turn";
    return out;
  }

  // PathClear from the axle over the returns near enough to matter: a rectangle from the axle
  // to `end`, `half` wide each side, lies within hypot(length, half) of the axle.
  bool PathFree(const Pose2& lidar, const Vec2& axle, const Vec2& end, double half) const {
    return dep::PathClear(rings_.Within(std::hypot((end - axle).norm(), half)), lidar, axle, end,
                          half);
  }
  // PathFree to the point moved on by the front overhang: the inflated body fits at `p` too
  // (used for targets kept from an earlier cycle, which the robot may really reach).
  bool BodyFits(const Pose2& lidar, const Vec2& axle, const Vec2& p,
                const RobotGeometry& robot) const {
    return PathFree(lidar, axle, dep::ArrivalEnd(axle, p, robot, config_.reach_margin),
                    robot.half_width() + config_.reach_margin);
  }

  DepConfig config_;
  dep::BeamTable table_;
  std::vector<int> collision_;
  std::vector<int> returns_;  // every return, for the reachability test
  dep::ReturnRings rings_;    // the same in the LiDAR frame, by distance from the axle
  std::vector<Obstacle> obstacles_;
  std::vector<Segment> segments_;
  bool has_last_target_ = false;
  Vec2 last_target_ = Vec2::Zero();
  double last_turn_threshold_ = 0.0;  // so a kept opening is still entered aligned
  bool rotating_ = false;             // turning on the spot until within align_angle
  bool after_turn_ = false;           // within turn_keep_distance of where a turn ended
  Vec2 turn_end_ = Vec2::Zero();
  bool turning_ = false;              // the last output was a turn on the spot (not stopped)
  int turn_way_ = 0;                  // the way of the current turn: +1 CCW, -1 CW, 0 none
  bool rings_fresh_ = false;          // rings_ were built from this cycle's scan
  bool last_is_goal_ = false;
  std::vector<TrailPoint> trail_;
  std::size_t trail_next_ = 0;  // ring position once trail_ is full
  Vec2 last_recorded_ = Vec2::Zero();
  double last_recorded_time_ = 0.0;  // simulated time of the last trail point, seconds
  std::vector<TrailPoint> near_trail_;  // this cycle's counting trail points near the robot
  double path_length_ = 0.0;    // travelled by the axle since Reset, metres
  Vec2 last_position_ = Vec2::Zero();  // at the last cycle (valid once trail_ is not empty)
  std::vector<Candidate> candidates_;
  Vec2 goal_ = Vec2::Zero();        // this cycle's goal
  double best_goal_distance_ = std::numeric_limits<double>::infinity();  // axle to goal, since Reset
  std::vector<DeadEnd> dead_ends_;
  std::size_t dead_end_next_ = 0;  // ring position once dead_ends_ is full
  bool blocked_ = false;           // this cycle ended in blocked-turn
  bool backing_ = false;           // backing out of a dead end
  Vec2 backout_start_ = Vec2::Zero();  // the axle where the turn was blocked
  std::vector<Vec2> body_points_;  // this cycle's returns in the robot frame, for backing out
  bool goal_visible_ = false;  // this cycle's Sec. 3.5 verdict, for the diagnostics
  Diagnostics diagnostics_;
  FullCircleMemo full_circle_memo_;
};

void DepPlanner::RecordTrail(const Vec2& position, double time_s) {
  // The first call records the first trail point, so an empty trail means no last position.
  if (!trail_.empty()) path_length_ += (position - last_position_).norm();
  last_position_ = position;
  const bool dwelt = config_.dwell_time > 0.0 && time_s - last_recorded_time_ >= config_.dwell_time;
  if (!trail_.empty() && !dwelt &&
      (position - last_recorded_).norm() < config_.visit_radius / 3.0) {
    return;
  }
  last_recorded_ = position;
  last_recorded_time_ = time_s;
  const TrailPoint p{position, path_length_};
  if (trail_.size() < kTrailCapacity) {
    trail_.push_back(p);
  } else {
    trail_[trail_next_] = p;
    trail_next_ = (trail_next_ + 1) % kTrailCapacity;
  }
}

double DepPlanner::VisitCost(const Vec2& point) const {
  const double r2 = config_.visit_radius * config_.visit_radius;
  // Trail points are recorded every visit_radius / 3 of travel, so one pass through the
  // disc's centre leaves 2 visit_radius / (visit_radius / 3) = 6 of them inside it.
  constexpr double kPointsPerPass = 6.0;
  const double limit = kPointsPerPass * config_.visit_cap;
  double count = 0.0;
  for (const TrailPoint& q : near_trail_) {
    if ((point - q.position).squaredNorm() < r2 && ++count >= limit) break;
  }
  if (count == 0.0) return 0.0;
  return std::clamp(count / kPointsPerPass, 1.0, config_.visit_cap);
}

PlannerOutput DepPlanner::Emit(const PlannerInput& in, const Vec2& target, bool is_goal,
                               const char* mode, double turn_threshold) {
  PlannerOutput out;
  out.target = target;
  out.target_is_goal = is_goal;
  const Vec2 d = target - in.pose.position();
  const double bearing = d.norm() > 1e-9 ? WrapAngle(std::atan2(d.y(), d.x()) - in.pose.theta)
                                         : 0.0;
  // A target behind: forward speed would only carry the robot away from it (docs/dep.md).
  out.motion = TurnOrTrack(bearing, config_.align_angle, turn_threshold, &rotating_);
  diagnostics_.mode = mode;
  diagnostics_.SetScalar("bearing", bearing);
  diagnostics_.SetScalar("goal_visible", goal_visible_ ? 1.0 : 0.0);
  PublishCandidates();
  last_is_goal_ = is_goal;
  has_last_target_ = true;
  last_target_ = target;
  last_turn_threshold_ = turn_threshold;
  return out;
}

void DepPlanner::CollectEvasionCandidates(const PlannerInput& in, const Pose2& lidar,
                                          const dep::TurnLimits& turns, double c_min,
                                          double d_int) {
  const Scan& scan = in.scan;
  const RobotGeometry& robot = in.robot;
  const Vec2 goal = in.goal.position();
  const bool reach = config_.reach_margin >= 0.0;
  // Step 3, Eqs. (16)-(18).
  dep::ValidateSegments(obstacles_, scan.ranges, c_min, &segments_, config_.half_plane_gaps);
  // Step 4, Eqs. (19)-(23): both points of every valid segment are candidates (Eq. (24)).
  for (const Segment& s : segments_) {
    if (!s.valid) continue;
    const dep::EvasionPair p = dep::EvasionPoints(s, scan.ranges, lidar, d_int);
    evasion_left().points.push_back(p.left);
    evasion_right().points.push_back(p.right);
    if (!reach) {
      candidates_.push_back(
          WithVisit(dep::ScoreCandidate(p.left, in.pose, goal, config_, false)));
      candidates_.push_back(
          WithVisit(dep::ScoreCandidate(p.right, in.pose, goal, config_, false)));
      continue;
    }
    // Ours: only points the axle can drive to in a straight line (docs/dep.md).
    for (const double side : {+1.0, -1.0}) {
      const int edge = side > 0.0 ? s.left_edge : s.right_edge;
      Vec2 point;
      if (dep::ReachableEvasionPoint(rings_, scan.ranges, lidar, in.pose, robot,
                                     config_.reach_margin, turns, edge, d_int, side,
                                     config_.reach_max_scale, &point)) {
        candidates_.push_back(
            WithVisit(dep::ScoreCandidate(point, in.pose, goal, config_, false)));
      }
    }
    if (!config_.gap_middle || s.gamma >= std::numbers::pi) continue;
    Vec2 middle;
    if (dep::ReachableGapMiddle(rings_, scan.ranges, lidar, in.pose, robot,
                                config_.reach_margin, turns, s, &middle)) {
      candidates_.push_back(
          WithVisit(dep::ScoreCandidate(middle, in.pose, goal, config_, false)));
    }
  }
}

int DepPlanner::MarkDeadEnd(const Pose2& pose, const RobotGeometry& robot) {
  const Vec2 centre =
      pose.position() + robot.front * Vec2(std::cos(pose.theta), std::sin(pose.theta));
  // One mark per place: a block within half a radius of a mark counts there again.
  const double r = 0.5 * config_.dead_end_radius;
  for (DeadEnd& d : dead_ends_) {
    if ((centre - d.centre).squaredNorm() < r * r) return ++d.hits;
  }
  const DeadEnd mark{centre, 1};
  if (dead_ends_.size() < kDeadEndCapacity) {
    dead_ends_.push_back(mark);
  } else {
    dead_ends_[dead_end_next_] = mark;
    dead_end_next_ = (dead_end_next_ + 1) % kDeadEndCapacity;
  }
  return 1;
}

void DepPlanner::BuildBodyPoints(const PlannerInput& in) {
  if (rings_fresh_) {
    dep::BodyPoints(rings_.InInputOrder(), in.robot.lidar_mount, &body_points_);
    return;
  }
  table_.Build(static_cast<int>(in.scan.size()));
  dep::BodyPoints(in.scan, table_, in.robot.lidar_mount, &body_points_);
}

PlannerOutput DepPlanner::Brake(const PlannerInput& in, PlannerOutput out) {
  if (config_.brake_time <= 0.0 || out.motion != Motion::kTrack || !IsFinite(in.pose)) {
    return out;
  }
  BuildBodyPoints(in);
  // Only clearances under brake_time * the top speed can bind (the PD never exceeds it).
  const double top = in.limits.wheel_max_speed * in.robot.wheel_radius;
  const double free = StraightClearance(body_points_, in.robot, kBrakeMargin, +1,
                                        config_.brake_time * top);
  out.speed_cap_mps = std::min(out.speed_cap_mps, free / config_.brake_time);
  return out;
}

bool DepPlanner::BackOut(const PlannerInput& in, PlannerOutput* out) {
  // Reverse only as far as the exact straight sweep behind the body allows (0.05 m margin,
  // 0.25 s ahead: more than one scan period), as the recovery layer does.
  constexpr double kMargin = 0.05;
  constexpr double kLookAhead = 0.25;
  if ((in.pose.position() - backout_start_).norm() >= config_.backout_distance) return false;
  BuildBodyPoints(in);
  const double step = config_.backout_speed * kLookAhead;
  if (StraightClearance(body_points_, in.robot, kMargin, -1, 2.0 * step) <= step) return false;
  diagnostics_.Clear();
  diagnostics_.mode = "back-out";
  out->target = backout_start_;
  // Still turning or rolling forward from the blocked cycle: stop first. Reversing at once
  // let the last of a turn on the spot carry the front corner into the obstacle.
  constexpr double kStillOmega = 0.05;  // rad/s
  constexpr double kStillV = 0.02;      // m/s
  if (std::abs(in.velocity.omega) > kStillOmega || in.velocity.v > kStillV) {
    out->motion = Motion::kStop;
    return true;
  }
  out->motion = Motion::kVelocity;
  out->v_mps = -config_.backout_speed;
  out->omega_radps = 0.0;
  return true;
}

PlannerOutput DepPlanner::Plan(const PlannerInput& given) {
  Scan full_circle;  // filled only for a scan that does not close the circle
  const PlannerInput in = FullCircleInput(given, &full_circle, &full_circle_memo_);
  rings_fresh_ = false;  // the rings are last cycle's until PlanCycle builds them
  if (backing_) {
    PlannerOutput out;
    if (IsFinite(in.pose) && BackOut(in, &out)) return out;
    backing_ = false;
  }
  blocked_ = false;
  PlannerOutput out = Brake(in, PlanCycle(in));
  // Ours (docs/dep.md, "Stopping before a turn"): the PD's forward speed carried the front
  // corner into the obstacle at the start of a turn on the spot.
  // Judged only before a turn starts: once turning, odometry's speed noise (it can exceed
  // the threshold while the wheels turn opposite ways) must not stop it again.
  constexpr double kStillV = 0.02;  // m/s, as backing out's
  if (out.motion != Motion::kRotateInPlace) {
    turning_ = false;
  } else if (config_.stop_before_turn && !turning_ && in.velocity.v > kStillV) {
    out.motion = Motion::kStop;
  } else {
    turning_ = true;
  }
  if (!blocked_ || (config_.dead_end_weight <= 0.0 && config_.backout_distance <= 0.0)) {
    return out;
  }
  // Ours (docs/dep.md, "Dead ends", "Backing out"): blocked both ways. Mark the place, and
  // back out of it unless it has been tried kMaxBackouts times.
  const int hits = MarkDeadEnd(in.pose, in.robot);
  if (config_.backout_distance <= 0.0 || hits > kMaxBackouts) return out;
  backout_start_ = in.pose.position();
  PlannerOutput back;
  if (!BackOut(in, &back)) return out;  // the rear is not free either: stop, as before
  backing_ = true;
  has_last_target_ = false;  // neither keep-last nor commitment leads back in
  rotating_ = false;
  turning_ = false;
  after_turn_ = false;
  return back;
}

PlannerOutput DepPlanner::PlanCycle(const PlannerInput& in) {
  diagnostics_.Clear();
  candidates_.clear();
  goal_visible_ = false;
  rings_fresh_ = false;
  const RobotGeometry& robot = in.robot;
  const Vec2 goal = in.goal.position();
  if (!IsFinite(in.pose) || !IsFinite(goal) || !IsFinite(robot.lidar_mount) ||
      !std::isfinite(robot.width) || robot.width <= 0.0) {
    // Nothing sane can be planned from a broken pose or geometry: stop, and say so.
    PlannerOutput out;
    out.target = IsFinite(in.pose) ? in.pose.position() : Vec2::Zero();
    out.motion = Motion::kStop;
    rotating_ = false;
    diagnostics_.mode = "invalid-input";
    return out;
  }
  const double rotate = config_.rotate_in_place_angle;
  if (config_.visit_weight > 0.0) RecordTrail(in.pose.position(), in.time_s);
  goal_ = goal;
  best_goal_distance_ = std::min(best_goal_distance_, (goal - in.pose.position()).norm());

  // The goal when reached: keep it so the controller can turn to the goal heading.
  if ((goal - in.pose.position()).norm() <= config_.goal_reached_radius) {
    goal_visible_ = true;
    candidates_.push_back(dep::ScoreCandidate(goal, in.pose, goal, config_, true));
    PlannerOutput out = Emit(in, goal, true, "goal-reached", rotate);
    out.motion = Motion::kTrack;  // the controller orients at the goal itself
    rotating_ = false;
    return out;
  }

  const Scan& scan = in.scan;
  const int n = static_cast<int>(scan.size());
  table_.Build(n);
  const Pose2 lidar = dep::LidarPose(in.pose, robot);
  const double d_int = DepLateralOffset(config_, robot);

  // Step 1, Eq. (14). No obstacle within d_max: straight to the goal (Sec. 3.1).
  // Every return too (for line of sight and reachability), in the same pass, and with
  // either test on their points in rings (braking reuses them on the way to the goal too).
  const bool reach = config_.reach_margin >= 0.0;
  const bool sight = config_.goal_line_of_sight;
  double min_range;
  if (reach || sight) {
    min_range = rings_.DetectAndBuild(scan, config_.d_max, table_,
                                      ToLocal(lidar, in.pose.position()), &collision_,
                                      &returns_);
    rings_fresh_ = true;
  } else {
    min_range = dep::DetectReturns(scan, config_.d_max, &collision_, &returns_);
  }
  if (collision_.empty()) {
    obstacles_.clear();
    segments_.clear();
    goal_visible_ = true;
    candidates_.push_back(dep::ScoreCandidate(goal, in.pose, goal, config_, true));
    return Emit(in, goal, true, "goal", rotate);
  }

  // Only trail points that count (travelled past) and could be near a candidate: every
  // candidate lies within reach_max_scale * (d_max + d_int) of the LiDAR. Not needed on the
  // cycles above, which score no evasion point.
  near_trail_.clear();
  if (config_.visit_weight > 0.0) {
    const double within = std::max(1.0, config_.reach_max_scale) * (config_.d_max + d_int) +
                          robot.lidar_mount.position().norm() + config_.visit_radius;
    for (const TrailPoint& q : trail_) {
      if (path_length_ - q.path_length >= config_.visit_radius &&
          (q.position - in.pose.position()).squaredNorm() <= within * within) {
        near_trail_.push_back(q);
      }
    }
  }

  // Step 2, Eq. (15).
  dep::ClusterObstacles(collision_, n, dep::DeltaMaxBeams(config_.delta_max, n), &obstacles_);

  // Step 5 before 4 only so the goal is the first candidate and wins ties.
  // The rings hold every return's point already (built above whenever `sight`).
  const dep::Visibility vis =
      sight ? dep::CheckGoalVisible(rings_.InInputOrder(), min_range, lidar, goal, d_int)
            : dep::CheckGoalVisible(collision_, scan.ranges, table_, min_range, lidar, goal,
                                    d_int);
  goal_visible_ = vis.visible();
  if (vis.visible()) {
    candidates_.push_back(dep::ScoreCandidate(goal, in.pose, goal, config_, true));
  }

  dep::TurnLimits turns;
  if (reach) {
    // Once per cycle: every candidate's turn is checked against the same two limits.
    turns = dep::ComputeTurnLimits(rings_.Within(dep::TurnReach(robot, config_.reach_margin)),
                                   lidar, in.pose, robot, config_.reach_margin);
    if (config_.turn_free_way) turns.long_way_min = config_.rotate_in_place_angle;
  }
  // Steps 3-4 at each eps level (docs/dep.md, "Footprint passability"): the paper's eps
  // first; a smaller one only while no candidate is new ground and the goal is hidden.
  double levels[kMaxEpsLevels];
  const int level_count = DepEpsLevels(config_, levels);
  const std::size_t base = candidates_.size();
  double eps_used = config_.eps;
  const auto collect = [&](double eps) {
    eps_used = eps;
    candidates_.resize(base);
    evasion_left().points.clear();
    evasion_right().points.clear();
    CollectEvasionCandidates(in, lidar, turns, DepCMin(eps, robot), robot.half_width() + eps);
  };
  int first_found = -1;  // the first level with any candidate, used when none is new ground
  bool fresh = false;
  for (int level = 0; level < level_count && !fresh; ++level) {
    collect(levels[level]);
    if (first_found < 0 && candidates_.size() > base) first_found = level;
    fresh = goal_visible_;
    for (std::size_t k = base; k < candidates_.size(); ++k) {
      fresh = fresh || (candidates_[k].j_visit == 0.0 && candidates_[k].j_dead == 0.0);
    }
  }
  if (!fresh && first_found >= 0 && first_found + 1 < level_count) collect(levels[first_found]);
  diagnostics_.SetScalar("eps", eps_used);

  // Ours: a turn on the spot is finished toward the target it started for while that target
  // stays reachable; re-choosing every cycle flips between points ahead and behind as J_angle
  // changes with the heading, and the robot turns back and forth on the spot for ever.
  // Also for turn_keep_distance of travel after the turn: re-chosen at once, an evasion point
  // that exists only while the robot faces away from it (a wall's end at d_max) flips the
  // target back, and the robot turns to and fro on the spot (docs/dep.md).
  if (rotating_) {
    after_turn_ = true;
    turn_end_ = in.pose.position();
  } else if (after_turn_ &&
             (in.pose.position() - turn_end_).norm() >= config_.turn_keep_distance) {
    after_turn_ = false;
  }
  if (reach && (rotating_ || after_turn_) && has_last_target_ &&
      (last_target_ - in.pose.position()).norm() > config_.goal_reached_radius) {
    const Vec2 d = last_target_ - in.pose.position();
    if (PathFree(lidar, in.pose.position(), last_target_,
                 robot.half_width() + config_.reach_margin) &&
        turns.Allows(WrapAngle(std::atan2(d.y(), d.x()) - in.pose.theta))) {
      const Vec2 keep = last_target_;
      return SteerTurn(in, Emit(in, keep, keep == goal, "keep-turn", last_turn_threshold_), false);
    }
  }

  // Ours (docs/dep.md, "Commitment"): the last evasion target stays a candidate, at a
  // discount of commit_bonus, until the axle is within commit_radius of it. A global point
  // need not vanish when the wall that made it leaves d_max (the closed end of a U beyond
  // d_max makes evasion points that disappear once the robot faces them). It must still be
  // reachable with the body fitting at it (ArrivalEnd); else the same point pulled 3/4 or
  // 1/2 of the way toward the axle, as far in as the body fits.
  int kept = -1;
  if (reach && config_.commit_bonus > 0.0 && has_last_target_ && !last_is_goal_) {
    const Vec2 axle = in.pose.position();
    for (const double f : {1.0, 0.75, 0.5}) {
      const Vec2 p = axle + f * (last_target_ - axle);
      const Vec2 d = p - axle;
      if (d.norm() <= config_.commit_radius) break;
      if (turns.Allows(WrapAngle(std::atan2(d.y(), d.x()) - in.pose.theta)) &&
          BodyFits(lidar, axle, p, robot)) {
        Candidate c = WithVisit(dep::ScoreCandidate(p, in.pose, goal, config_, false));
        c.cost -= config_.commit_bonus;
        kept = static_cast<int>(candidates_.size());
        candidates_.push_back(c);
        break;
      }
    }
  }

  // Step 6, Eq. (28).
  const int best = dep::SelectMinCost(candidates_);
  if (best >= 0) {
    const Candidate& c = candidates_[static_cast<std::size_t>(best)];
    return SteerTurn(in,
                     Emit(in, c.point, c.is_goal,
                          c.is_goal ? "goal" : (best == kept ? "keep-target" : "evasion"), rotate),
                     false);
  }

  // No candidate. Keep the last target while the way to it is still clear and it is not
  // reached; this rides out cycles where a passable gap's edges flicker below C_min.
  // With the reachability test on, also the body must still fit at the kept target from
  // where the axle is now: the LiDAR corridor is empty for a target close ahead of the axle
  // (it starts at the LiDAR, 0.35 m ahead), and all 7 bundled-suite collisions of dep were
  // the PD driving the front into an obstacle toward such a target in keep-last.
  const bool last_clear =
      config_.keep_last && has_last_target_ &&
      dep::CorridorFree(collision_, scan.ranges, table_, lidar, last_target_, d_int) &&
      (!reach || BodyFits(lidar, in.pose.position(), last_target_, robot));
  if (last_clear && (last_target_ - in.pose.position()).norm() > config_.goal_reached_radius) {
    const Vec2 keep = last_target_;
    return SteerTurn(in, Emit(in, keep, keep == goal, "keep-last", last_turn_threshold_), true);
  }
  if (!config_.fallback_turn) {
    // The paper gives no rule here: stand still and say so (docs/results.md, "dep_paper").
    PlannerOutput out;
    out.target = in.pose.position();
    out.motion = Motion::kStop;
    out.no_admissible_motion = true;
    rotating_ = false;
    diagnostics_.mode = "no-candidate";
    diagnostics_.SetScalar("goal_visible", 0.0);
    return out;
  }
  // Else face the widest opening (the way out of a U lies there) and drive into it once
  // aligned; enclosed, only turn toward the longest return.
  const dep::Opening opening = dep::FindOpening(segments_, scan.ranges);
  const double a = lidar.theta + opening.angle;
  const Vec2 target = lidar.position() + config_.d_max * Vec2(std::cos(a), std::sin(a));
  PlannerOutput out = Emit(in, target, false, opening.is_gap ? "turn-widest" : "enclosed",
                           config_.align_angle);
  if (!opening.is_gap) {
    out.motion = Motion::kRotateInPlace;
    rotating_ = true;
  }
  return SteerTurn(in, out, true);
}

}  // namespace

std::unique_ptr<Planner> MakeDepPlanner(const DepConfig& config) {
  return std::make_unique<DepPlanner>(config);
}

std::unique_ptr<PlannerConfig> DepDefaultConfig() {
  return std::make_unique<TypedConfig<DepPlanner>>();
}

}  // namespace depbench::planners
