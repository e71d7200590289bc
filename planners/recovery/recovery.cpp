#include "planners/recovery/recovery.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planners/error.h"
#include "planners/footprint.h"

namespace depbench::planners::recovery {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Trail spacing, metres: fine enough that backing up follows the path driven within a few cm.
constexpr double kTrailSpacing = 0.05;
// Trail length kept: 400 points = 20 m, far more than one backup needs.
constexpr std::size_t kTrailCapacity = 400;
// Turning: the candidate headings are every 15 deg the sweep allows, up to a half turn each
// way; turning ends within 0.05 rad of the heading chosen.
constexpr double kTurnStep = kPi / 12.0;
constexpr double kTurnDone = 0.05;
// Yaw rates, rad/s: 0.8 is about half the PD's turn on the spot (1.5 rad/s), gentle enough
// that the 0.25 s look-ahead below covers a scan period; 0.5 steering while reversing.
constexpr double kTurnRate = 0.8;
constexpr double kReverseSteer = 0.5;
// How far ahead in time each motion is checked against the sweep, seconds: more than one
// scan period (0.18 s at the A1's 5.5 Hz).
constexpr double kLookAhead = 0.25;
// Forward clearance that counts in choosing a heading, metres (beyond it every heading is
// equally open).
constexpr double kOpenEnough = 3.0;

bool In(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// Points of `points` (robot frame) in the frame turned by `turn` about the axle.
void Rotated(const std::vector<Vec2>& points, double turn, std::vector<Vec2>* out) {
  const double c = std::cos(turn);
  const double s = std::sin(turn);
  out->clear();
  for (const Vec2& p : points) out->emplace_back(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
}

}  // namespace

const char* ToString(RecoveryMode mode) {
  switch (mode) {
    case RecoveryMode::kNone: return "none";
    case RecoveryMode::kTurn: return "turn";
    case RecoveryMode::kBackup: return "backup";
  }
  return "none";
}

bool ParseRecoveryMode(const std::string& text, RecoveryMode* mode) {
  for (const RecoveryMode m : {RecoveryMode::kNone, RecoveryMode::kTurn, RecoveryMode::kBackup}) {
    if (text == ToString(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

bool RecoveryConfig::Validate(std::string* error) const {
  if (!In(no_progress_time, 0.5, 3600.0)) {
    return Fail(error, "recovery.no_progress_time: must be in [0.5, 3600] s");
  }
  if (!In(progress_distance, 0.001, 10.0)) {
    return Fail(error, "recovery.progress_distance: must be in [0.001, 10] m");
  }
  if (!In(blocked_time, 0.0, 3600.0)) return Fail(error, "recovery.blocked_time: must be in [0, 3600] s");
  if (!In(backup_distance, 0.0, 5.0)) return Fail(error, "recovery.backup_distance: must be in [0, 5] m");
  if (!In(backup_speed, 0.01, 1.0)) return Fail(error, "recovery.backup_speed: must be in [0.01, 1] m/s");
  if (!In(margin, 0.0, 0.5)) return Fail(error, "recovery.margin: must be in [0, 0.5] m");
  if (max_attempts < 1 || max_attempts > 1000) {
    return Fail(error, "recovery.max_attempts: must be an integer in [1, 1000]");
  }
  if (!In(attempt_radius, 0.0, 100.0)) return Fail(error, "recovery.attempt_radius: must be in [0, 100] m");
  if (!In(max_duration, 0.5, 3600.0)) return Fail(error, "recovery.max_duration: must be in [0.5, 3600] s");
  return true;
}

Recovery::Recovery(const RecoveryConfig& config) : config_(config) {
  trail_.reserve(kTrailCapacity);
  attempts_.reserve(64);
  points_.reserve(1080);
}

void Recovery::Reset() {
  phase_ = Phase::kIdle;
  counts_ = {};
  has_anchor_ = false;
  blocked_ = false;
  trail_.clear();
  attempts_.clear();
  points_.clear();
}

Vec2 Recovery::TrailPointBack(const Vec2& here, double distance) const {
  if (trail_.empty()) return here;
  double along = (here - trail_.back()).norm();
  for (std::size_t k = trail_.size() - 1; k > 0; --k) {
    if (along >= distance) return trail_[k];
    along += (trail_[k] - trail_[k - 1]).norm();
  }
  return trail_.front();
}

void Recovery::ScanPoints(const PlannerInput& in) {
  points_.clear();
  const std::size_t n = in.scan.size();
  if (n == 0) return;
  const Pose2& mount = in.robot.lidar_mount;
  const double cm = std::cos(mount.theta);
  const double sm = std::sin(mount.theta);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = in.scan.ranges[i];
    if (!(d != kNoReturn && d > in.scan.range_min && std::isfinite(d))) continue;
    const double a = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);  // Scan contract
    const double lx = d * std::cos(a);
    const double ly = d * std::sin(a);
    points_.emplace_back(mount.x + cm * lx - sm * ly, mount.y + sm * lx + cm * ly);
  }
}

PlannerOutput Recovery::Step(const PlannerInput& in, const PlannerOutput& planned) {
  if (config_.mode == RecoveryMode::kNone || !IsFinite(in.pose)) return planned;
  const double t = in.time_s;
  const Vec2 here = in.pose.position();
  if (phase_ == Phase::kIdle) {
    // The trail grows only while the planner drives; backing up retraces it.
    if (trail_.empty() || (here - trail_.back()).norm() >= kTrailSpacing) {
      if (trail_.size() == kTrailCapacity) trail_.erase(trail_.begin(), trail_.begin() + 100);
      trail_.push_back(here);
    }
    if (planned.no_admissible_motion) {
      if (!blocked_) blocked_since_ = t;
      blocked_ = true;
    } else {
      blocked_ = false;
    }
    if (!has_anchor_ || (here - anchor_).norm() > config_.progress_distance) {
      has_anchor_ = true;
      anchor_ = here;
      anchor_t_ = t;
    }
    const bool blocked = blocked_ && t - blocked_since_ >= config_.blocked_time;
    const bool no_progress = t - anchor_t_ >= config_.no_progress_time;
    if (!blocked && !no_progress) return planned;
    int near = 0;
    for (const Vec2& a : attempts_) near += (a - here).norm() < config_.attempt_radius ? 1 : 0;
    if (near >= config_.max_attempts) {
      // Given up here: the planner drives on alone, and the run's stuck monitor decides.
      ++counts_.gave_up;
      anchor_t_ = t;
      blocked_ = false;
      return planned;
    }
    Start(in, blocked);
  } else {
    counts_.active_s += t - last_t_;
  }
  last_t_ = t;
  if (t - start_t_ >= config_.max_duration) return Finish(in, planned);
  PlannerOutput out = phase_ == Phase::kBackup ? Backup(in) : Turn(in);
  if (phase_ == Phase::kIdle) return Finish(in, planned);
  return out;
}

void Recovery::Start(const PlannerInput& in, bool blocked) {
  ++counts_.triggers;
  ++(blocked ? counts_.blocked : counts_.no_progress);
  if (attempts_.size() < attempts_.capacity()) attempts_.push_back(in.pose.position());
  start_t_ = last_t_ = in.time_s;
  start_position_ = last_position_ = in.pose.position();
  backed_ = 0.0;
  turned_ = 0.0;
  turn_way_ = 0;
  last_theta_ = in.pose.theta;
  if (config_.mode == RecoveryMode::kBackup && config_.backup_distance > 0.0) {
    phase_ = Phase::kBackup;
    backup_goal_ = TrailPointBack(in.pose.position(), config_.backup_distance);
  } else {
    phase_ = Phase::kTurn;
  }
}

TurnLimits Recovery::FreeTurns(const RobotGeometry& robot) const {
  TurnLimits limits = BodyTurnLimits(points_, robot, config_.margin);
  // Already within the margin of a point (the planner drove close): the bare body's sweep.
  if (limits.ccw < 0.0) limits = BodyTurnLimits(points_, robot, 0.0);
  return limits;
}

PlannerOutput Recovery::Backup(const PlannerInput& in) {
  const Vec2 here = in.pose.position();
  backed_ += (here - last_position_).norm();
  last_position_ = here;
  ScanPoints(in);
  const double clear = StraightClearance(points_, in.robot, config_.margin, -1, 1.0);
  const double step = config_.backup_speed * kLookAhead;
  if (backed_ >= config_.backup_distance - 0.01 || clear <= step) {
    // Far enough, or the rear is about to touch: turn instead.
    if (backed_ >= 0.01) ++counts_.backups;
    counts_.backed_m += backed_;
    // The trail backed over is behind the robot no more: the next backup starts from here.
    while (trail_.size() > 1 && (trail_.back() - start_position_).norm() < backed_ - kTrailSpacing) {
      trail_.pop_back();
    }
    backed_ = 0.0;
    phase_ = Phase::kTurn;
    turn_way_ = 0;
    return Turn(in);
  }
  // Steer the rear toward the trail point (reverse heading error), but never round a point
  // that lies ahead: then straight back.
  double omega = 0.0;
  const Vec2 to = backup_goal_ - here;
  if (to.norm() > 0.05) {
    const double e = WrapAngle(std::atan2(to.y(), to.x()) - (in.pose.theta + kPi));
    if (std::abs(e) < kPi / 2.0) omega = std::clamp(1.5 * e, -kReverseSteer, kReverseSteer);
  }
  if (omega != 0.0) {
    const TurnLimits limits = FreeTurns(in.robot);
    if (!limits.Allows(omega * kLookAhead)) omega = 0.0;
  }
  PlannerOutput out;
  out.motion = Motion::kVelocity;
  out.v_mps = -config_.backup_speed;
  out.omega_radps = omega;
  out.target = backup_goal_;
  return out;
}

PlannerOutput Recovery::Turn(const PlannerInput& in) {
  if (phase_ != Phase::kTurn) return PlannerOutput{};
  turned_ += std::abs(WrapAngle(in.pose.theta - last_theta_));
  last_theta_ = in.pose.theta;
  if (turn_way_ == 0) {
    // Choose the heading: the free sweep each way, in 15 deg steps up to a half turn; the
    // one the body can drive farthest along from, plus half a metre for facing the goal.
    ScanPoints(in);
    const TurnLimits limits = FreeTurns(in.robot);
    const Vec2 g = in.goal.position() - in.pose.position();
    const double goal_bearing = std::atan2(g.y(), g.x());
    double best = -kInf;
    std::vector<Vec2> rotated;
    rotated.reserve(points_.size());
    for (const int way : {+1, -1}) {
      const double limit = std::min(way > 0 ? limits.ccw : limits.cw, kPi + 1e-9) - kTurnDone;
      for (double a = kTurnStep; a <= limit; a += kTurnStep) {
        const double turn = way * a;
        Rotated(points_, turn, &rotated);
        const double open = StraightClearance(rotated, in.robot, config_.margin, +1, kOpenEnough);
        const double score =
            open + 0.5 * std::cos(WrapAngle(in.pose.theta + turn - goal_bearing));
        if (score > best + 1e-9) {
          best = score;
          turn_target_ = a;
          turn_way_ = way;
        }
      }
    }
    turned_ = 0.0;
    if (turn_way_ == 0) {  // no 15 deg turn is free either way
      phase_ = Phase::kIdle;
      return PlannerOutput{};
    }
  }
  const double remaining = turn_target_ - turned_;
  ScanPoints(in);
  const TurnLimits limits = FreeTurns(in.robot);
  const double rate = std::clamp(1.5 * remaining, 0.2, kTurnRate);
  const double free = turn_way_ > 0 ? limits.ccw : limits.cw;
  if (remaining <= kTurnDone || free <= rate * kLookAhead) {
    if (turned_ >= 0.1) ++counts_.turns;
    phase_ = Phase::kIdle;
    return PlannerOutput{};
  }
  PlannerOutput out;
  out.motion = Motion::kVelocity;
  out.v_mps = 0.0;
  out.omega_radps = turn_way_ * rate;
  const double h = in.pose.theta + turn_way_ * remaining;
  out.target = in.pose.position() + Vec2(std::cos(h), std::sin(h));
  return out;
}

PlannerOutput Recovery::Finish(const PlannerInput& in, const PlannerOutput& planned) {
  if (phase_ == Phase::kBackup) counts_.backed_m += backed_;
  phase_ = Phase::kIdle;
  has_anchor_ = true;
  anchor_ = in.pose.position();
  anchor_t_ = in.time_s;
  blocked_ = false;
  return planned;
}

}  // namespace depbench::planners::recovery
