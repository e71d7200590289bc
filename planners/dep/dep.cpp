#include "planners/dep/dep.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "planners/dep/dep_steps.h"

namespace depbench::planners {
namespace {

bool Fail(std::string* error, const char* field, const char* allowed, double got) {
  if (error) {
    char value[32];
    std::snprintf(value, sizeof(value), "%.17g", got);
    *error = std::string(field) + " must be " + allowed + " (got " + value + ")";
  }
  return false;
}

}  // namespace

bool DepConfig::Validate(std::string* error) const {
  if (!std::isfinite(d_max) || d_max <= 0.0)
    return Fail(error, "d_max", "a finite distance > 0 m", d_max);
  if (!std::isfinite(eps) || eps < 0.0) return Fail(error, "eps", "a finite distance >= 0 m", eps);
  if (!std::isfinite(w_dist) || w_dist < 0.0)
    return Fail(error, "w_dist", "a finite weight >= 0", w_dist);
  if (!std::isfinite(w_angle) || w_angle < 0.0)
    return Fail(error, "w_angle", "a finite weight >= 0", w_angle);
  if (w_dist == 0.0 && w_angle == 0.0)
    return Fail(error, "w_angle", "> 0 when w_dist is 0 (both 0 leaves no cost)", w_angle);
  // Past pi/2 a "gap" of a quarter circle would count as part of one obstacle.
  if (!std::isfinite(delta_max) || delta_max < 0.0 || delta_max > std::numbers::pi / 2.0)
    return Fail(error, "delta_max", "an angle in [0, pi/2] rad", delta_max);
  if (!std::isfinite(rotate_in_place_angle) || rotate_in_place_angle <= 0.0 ||
      rotate_in_place_angle > std::numbers::pi)
    return Fail(error, "rotate_in_place_angle", "an angle in (0, pi] rad", rotate_in_place_angle);
  if (!std::isfinite(goal_reached_radius) || goal_reached_radius < 0.0)
    return Fail(error, "goal_reached_radius", "a finite distance >= 0 m", goal_reached_radius);
  if (!std::isfinite(align_angle) || align_angle <= 0.0 || align_angle > rotate_in_place_angle)
    return Fail(error, "align_angle", "an angle in (0, rotate_in_place_angle] rad", align_angle);
  if (!std::isfinite(reach_margin))
    return Fail(error, "reach_margin", "a finite distance, m (negative: no test)", reach_margin);
  if (!std::isfinite(reach_max_scale) || reach_max_scale < 1.0 || reach_max_scale > 10.0)
    return Fail(error, "reach_max_scale", "a factor in [1, 10]", reach_max_scale);
  if (gap_middle != 0.0 && gap_middle != 1.0)
    return Fail(error, "gap_middle", "0 (off) or 1 (on)", gap_middle);
  if (goal_line_of_sight != 0.0 && goal_line_of_sight != 1.0)
    return Fail(error, "goal_line_of_sight", "0 (paper) or 1 (every return)", goal_line_of_sight);
  if (!std::isfinite(commit_radius) || commit_radius < 0.0)
    return Fail(error, "commit_radius", "a finite distance >= 0 m", commit_radius);
  if (!std::isfinite(commit_bonus) || commit_bonus < 0.0)
    return Fail(error, "commit_bonus", "a finite cost >= 0 (0: no commitment)", commit_bonus);
  if (!std::isfinite(visit_weight) || visit_weight < 0.0)
    return Fail(error, "visit_weight", "a finite weight >= 0 (0: no trail memory)", visit_weight);
  if (!std::isfinite(visit_radius) || visit_radius <= 0.0 || visit_radius > 10.0)
    return Fail(error, "visit_radius", "a distance in (0, 10] m", visit_radius);
  return true;
}

std::vector<ParamBinding> DepParamBindings(DepConfig* c) {
  return {
      {"d_max", &c->d_max, "detection radius d_max of Eq. (14), m; paper 2.0"},
      {"eps", &c->eps, "safety distance eps of Eqs. (17), (19), m; paper 0.35"},
      {"w_dist", &c->w_dist, "weight of J_dist_norm, Eq. (25); paper 1"},
      {"w_angle", &c->w_angle, "weight of J_angle_norm, Eq. (25); paper 0.5"},
      {"delta_max", &c->delta_max, "clustering gap Delta_max of Eq. (15), rad; 0.0524 (3 deg)"},
      {"rotate_in_place_angle", &c->rotate_in_place_angle,
       "turn on the spot for targets further off the heading, rad; pi/2 (pi: only fallback)"},
      {"goal_reached_radius", &c->goal_reached_radius,
       "within this distance of the goal, target the goal regardless, m; 0.15"},
      {"align_angle", &c->align_angle,
       "turning on the spot ends once the target is this close to the heading, rad; 0.2"},
      {"reach_margin", &c->reach_margin,
       "evasion point reachable: axle-to-point line clears returns by half width + this, m; "
       "0.1 (negative: off, the paper)"},
      {"reach_max_scale", &c->reach_max_scale,
       "unreachable evasion points move out up to this multiple of d_int; 2 (1: drop only)"},
      {"gap_middle", &c->gap_middle,
       "1: the middle of each valid gap under pi is a candidate too (needs reach_margin >= 0); "
       "0: off"},
      {"goal_line_of_sight", &c->goal_line_of_sight,
       "1: the goal's corridor (Sec. 3.5 b) is tested against every return; 0: only against "
       "collision points within d_max (the paper)"},
      {"commit_radius", &c->commit_radius,
       "the last evasion target stays a candidate until the axle is this close, m; 0.3"},
      {"commit_bonus", &c->commit_bonus,
       "cost discount of the last evasion target (commitment); 0.1 (0: off, the paper)"},
      {"visit_weight", &c->visit_weight,
       "weight of J_visit, 1 for evasion points within visit_radius of the trail; 1 (0: off, "
       "the paper)"},
      {"visit_radius", &c->visit_radius, "trail disc radius for J_visit, m; 1.5 (C_min)"},
  };
}

double DepCMin(const DepConfig& config, const RobotGeometry& robot) {
  return robot.width + 2.0 * config.eps;  // Eq. (17); L is the body width (NOTES.md)
}

double DepLateralOffset(const DepConfig& config, const RobotGeometry& robot) {
  return robot.half_width() + config.eps;  // d_IntPoint, Sec. 3.4
}

namespace {

using dep::Obstacle;
using dep::Segment;

class DepPlanner final : public Planner {
 public:
  DepPlanner() { Reserve(); }

  bool Configure(const ParamMap& params, std::string* error) override {
    DepConfig next;  // on top of the defaults (planner.h)
    const std::vector<ParamBinding> bindings = DepParamBindings(&next);
    if (!ApplyParams(bindings, params, error)) return false;
    if (!next.Validate(error)) return false;
    config_ = next;
    Reset();
    return true;
  }

  ParamMap Parameters() const override {
    DepConfig copy = config_;
    return ReadParams(DepParamBindings(&copy));
  }

  void Reset() override {
    has_last_target_ = false;
    last_target_ = Vec2::Zero();
    last_turn_threshold_ = 0.0;
    rotating_ = false;
    last_is_goal_ = false;
    trail_.clear();
    trail_next_ = 0;
    path_length_ = 0.0;
    diagnostics_.Clear();
    Reserve();
  }

  PlannerOutput Plan(const PlannerInput& in) override;

  const PlanDiagnostics& diagnostics() const override { return diagnostics_; }

 private:
  void Reserve() {
    // Enough for a 1080-beam scan and 64 obstacles; a larger scan grows them once.
    collision_.reserve(1080);
    returns_.reserve(1080);
    rings_.Reserve(1080);
    obstacles_.reserve(64);
    segments_.reserve(64);
    diagnostics_.evasion_left.reserve(64);
    diagnostics_.evasion_right.reserve(64);
    diagnostics_.candidates.reserve(129);
    trail_.reserve(kTrailCapacity);
    near_trail_.reserve(kTrailCapacity);
  }

  // Ours (docs/dep.md, "Trail memory"): where the axle has been, in the odometry frame, with
  // the path length at which each point was recorded. A ring: past kTrailCapacity points
  // (about 2 km at the default 0.5 m spacing) the oldest are forgotten.
  struct TrailPoint {
    Vec2 position;
    double path_length;
  };
  static constexpr std::size_t kTrailCapacity = 4096;
  void RecordTrail(const Vec2& position);
  // J_visit of `point`: 1 within visit_radius of a trail point that counts, else 0.
  double VisitCost(const Vec2& point) const;
  // Adds the trail term to a scored evasion point.
  Candidate WithVisit(Candidate c) const {
    if (config_.visit_weight > 0.0 && !c.is_goal) {
      c.j_visit = VisitCost(c.point);
      c.cost += config_.visit_weight * c.j_visit;
    }
    return c;
  }

  // Sets target, bearing, motion and remembers the target for "keep-last". Turning on the
  // spot starts beyond `turn_threshold` and ends within align_angle (hysteresis).
  PlannerOutput Emit(const PlannerInput& in, const Vec2& target, bool is_goal, const char* mode,
                     double turn_threshold);

  // Ours (docs/dep.md): with the reachability test on, a fallback turn on the spot whose
  // sweep would touch a return becomes a stop (mode "blocked-turn").
  PlannerOutput GuardTurn(const PlannerInput& in, PlannerOutput out) {
    if (config_.reach_margin < 0.0 || out.motion != Motion::kRotateInPlace) return out;
    const Vec2 d = out.target - in.pose.position();
    if (dep::ComputeTurnLimits(rings_.Within(dep::TurnReach(in.robot, 0.0)),
                               dep::LidarPose(in.pose, in.robot), in.pose, in.robot, 0.0)
            .Allows(WrapAngle(std::atan2(d.y(), d.x()) - in.pose.theta))) {
      return out;
    }
    out.motion = Motion::kStop;
    rotating_ = false;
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
  bool last_is_goal_ = false;
  std::vector<TrailPoint> trail_;
  std::size_t trail_next_ = 0;  // ring position once trail_ is full
  Vec2 last_recorded_ = Vec2::Zero();
  std::vector<TrailPoint> near_trail_;  // this cycle's counting trail points near the robot
  double path_length_ = 0.0;    // travelled by the axle since Reset, metres
  Vec2 last_position_ = Vec2::Zero();  // at the last cycle (valid once trail_ is not empty)
  PlanDiagnostics diagnostics_;
};

void DepPlanner::RecordTrail(const Vec2& position) {
  // The first call records the first trail point, so an empty trail means no last position.
  if (!trail_.empty()) path_length_ += (position - last_position_).norm();
  last_position_ = position;
  if (!trail_.empty() &&
      (position - last_recorded_).norm() < config_.visit_radius / 3.0) {
    return;
  }
  last_recorded_ = position;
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
  for (const TrailPoint& q : near_trail_) {
    if ((point - q.position).squaredNorm() < r2) return 1.0;
  }
  return 0.0;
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
  rotating_ = std::abs(bearing) > (rotating_ ? config_.align_angle : turn_threshold);
  out.motion = rotating_ ? Motion::kRotateInPlace : Motion::kTrack;
  diagnostics_.chosen_direction = bearing;
  diagnostics_.mode = mode;
  last_is_goal_ = is_goal;
  has_last_target_ = true;
  last_target_ = target;
  last_turn_threshold_ = turn_threshold;
  return out;
}

PlannerOutput DepPlanner::Plan(const PlannerInput& in) {
  diagnostics_.Clear();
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
  if (config_.visit_weight > 0.0) RecordTrail(in.pose.position());

  // The goal when reached: keep it so the controller can turn to the goal heading.
  if ((goal - in.pose.position()).norm() <= config_.goal_reached_radius) {
    diagnostics_.goal_visible = true;
    diagnostics_.candidates.push_back(dep::ScoreCandidate(goal, in.pose, goal, config_, true));
    PlannerOutput out = Emit(in, goal, true, "goal-reached", rotate);
    out.motion = Motion::kTrack;  // the controller orients at the goal itself
    rotating_ = false;
    return out;
  }

  const Scan& scan = in.scan;
  const int n = static_cast<int>(scan.size());
  table_.Build(n);
  const Pose2 lidar = dep::LidarPose(in.pose, robot);
  const double c_min = DepCMin(config_, robot);
  const double d_int = DepLateralOffset(config_, robot);

  // Step 1, Eq. (14). No obstacle within d_max: straight to the goal (Sec. 3.1).
  // Every return too (for line of sight and reachability), in the same pass.
  const double min_range = dep::DetectReturns(scan, config_.d_max, &collision_, &returns_);
  if (collision_.empty()) {
    obstacles_.clear();
    segments_.clear();
    diagnostics_.goal_visible = true;
    diagnostics_.candidates.push_back(dep::ScoreCandidate(goal, in.pose, goal, config_, true));
    return Emit(in, goal, true, "goal", rotate);
  }

  // Only trail points that count (travelled past) and could be near a candidate: every
  // candidate lies within reach_max_scale * (d_max + d_int) of the LiDAR. Not needed on the
  // cycles above, which score no evasion point.
  near_trail_.clear();
  if (config_.visit_weight > 0.0) {
    const double reach = std::max(1.0, config_.reach_max_scale) * (config_.d_max + d_int) +
                         robot.lidar_mount.position().norm() + config_.visit_radius;
    for (const TrailPoint& q : trail_) {
      if (path_length_ - q.path_length >= config_.visit_radius &&
          (q.position - in.pose.position()).squaredNorm() <= reach * reach) {
        near_trail_.push_back(q);
      }
    }
  }

  // Steps 2-3, Eqs. (15)-(18).
  dep::ClusterObstacles(collision_, n, dep::DeltaMaxBeams(config_.delta_max, n), &obstacles_);
  dep::ValidateSegments(obstacles_, scan.ranges, c_min, &segments_);

  // Step 5 before 4 only so the goal is the first candidate and wins ties.
  const bool reach = config_.reach_margin >= 0.0;
  const bool sight = config_.goal_line_of_sight == 1.0;
  if (reach || sight) {
    rings_.Build(returns_, scan.ranges, table_, ToLocal(lidar, in.pose.position()));
  }
  const dep::Visibility vis = dep::CheckGoalVisible(sight ? returns_ : collision_, scan.ranges,
                                                    table_, min_range, lidar, goal, d_int);
  diagnostics_.goal_visible = vis.visible();
  if (vis.visible()) {
    diagnostics_.candidates.push_back(dep::ScoreCandidate(goal, in.pose, goal, config_, true));
  }

  // Step 4, Eqs. (19)-(23): both points of every valid segment are candidates (Eq. (24)).
  dep::TurnLimits turns;
  if (reach) {
    // Once per cycle: every candidate's turn is checked against the same two limits.
    turns = dep::ComputeTurnLimits(rings_.Within(dep::TurnReach(robot, config_.reach_margin)),
                                   lidar, in.pose, robot, config_.reach_margin);
  }
  for (const Segment& s : segments_) {
    if (!s.valid) continue;
    const dep::EvasionPair p = dep::EvasionPoints(s, scan.ranges, lidar, d_int);
    diagnostics_.evasion_left.push_back(p.left);
    diagnostics_.evasion_right.push_back(p.right);
    if (!reach) {
      diagnostics_.candidates.push_back(
          WithVisit(dep::ScoreCandidate(p.left, in.pose, goal, config_, false)));
      diagnostics_.candidates.push_back(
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
        diagnostics_.candidates.push_back(
            WithVisit(dep::ScoreCandidate(point, in.pose, goal, config_, false)));
      }
    }
    if (config_.gap_middle == 0.0 || s.gamma >= std::numbers::pi) continue;
    Vec2 middle;
    if (dep::ReachableGapMiddle(rings_, scan.ranges, lidar, in.pose, robot,
                                config_.reach_margin, turns, s, &middle)) {
      diagnostics_.candidates.push_back(
          WithVisit(dep::ScoreCandidate(middle, in.pose, goal, config_, false)));
    }
  }

  // Ours: a turn on the spot is finished toward the target it started for while that target
  // stays reachable; re-choosing every cycle flips between points ahead and behind as J_angle
  // changes with the heading, and the robot turns back and forth on the spot for ever.
  if (reach && rotating_ && has_last_target_ &&
      (last_target_ - in.pose.position()).norm() > config_.goal_reached_radius) {
    const Vec2 d = last_target_ - in.pose.position();
    if (PathFree(lidar, in.pose.position(), last_target_,
                 robot.half_width() + config_.reach_margin) &&
        turns.Allows(WrapAngle(std::atan2(d.y(), d.x()) - in.pose.theta))) {
      const Vec2 keep = last_target_;
      return Emit(in, keep, keep == goal, "keep-turn", last_turn_threshold_);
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
        kept = static_cast<int>(diagnostics_.candidates.size());
        diagnostics_.candidates.push_back(c);
        break;
      }
    }
  }

  // Step 6, Eq. (28).
  const int best = dep::SelectMinCost(diagnostics_.candidates);
  if (best >= 0) {
    const Candidate& c = diagnostics_.candidates[static_cast<std::size_t>(best)];
    return Emit(in, c.point, c.is_goal,
                c.is_goal ? "goal" : (best == kept ? "keep-target" : "evasion"), rotate);
  }

  // No candidate. Keep the last target while the way to it is still clear and it is not
  // reached; this rides out cycles where a passable gap's edges flicker below C_min.
  // With the reachability test on, also the body must still fit at the kept target from
  // where the axle is now: the LiDAR corridor is empty for a target close ahead of the axle
  // (it starts at the LiDAR, 0.35 m ahead), and all 7 bundled-suite collisions of dep were
  // the PD driving the front into an obstacle toward such a target in keep-last.
  const bool last_clear =
      has_last_target_ &&
      dep::CorridorFree(collision_, scan.ranges, table_, lidar, last_target_, d_int) &&
      (!reach || BodyFits(lidar, in.pose.position(), last_target_, robot));
  if (last_clear && (last_target_ - in.pose.position()).norm() > config_.goal_reached_radius) {
    const Vec2 keep = last_target_;
    return GuardTurn(in, Emit(in, keep, keep == goal, "keep-last", last_turn_threshold_));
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
  return GuardTurn(in, out);
}

}  // namespace

std::unique_ptr<Planner> CreateDepPlanner() { return std::make_unique<DepPlanner>(); }

}  // namespace depbench::planners
