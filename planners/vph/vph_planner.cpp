#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "planners/vph/vph.h"
#include "planners/vph/vph_steps.h"

namespace depbench::planners {
namespace {

// Below this the bearing of a target from the axle would swing with each centimetre of
// motion between planning cycles, metres.
constexpr double kMinTargetDistance = 0.1;

bool Fail(std::string* error, const char* field, double value, const char* allowed) {
  if (error) {
    std::ostringstream os;
    os << "vph." << field << " = " << value << " is out of range: must be " << allowed;
    *error = os.str();
  }
  return false;
}

bool FiniteAtLeast(double v, double lo) { return std::isfinite(v) && v >= lo; }

// Every VphConfig field as a double, so the ParamBinding machinery can reach it.
struct Shadow {
  double r_safety_factor, d_f, d_f_speed_gain, w_max, clip, clip_angle, k1, k2, v_max, a_brake,
      lookahead, rotate_in_place_angle, align_angle;
};

Shadow ToShadow(const VphConfig& c) {
  return {c.r_safety_factor, c.d_f, c.d_f_speed_gain, c.w_max, c.clip ? 1.0 : 0.0,
          c.clip_angle, c.k1, c.k2, c.v_max, c.a_brake, c.lookahead, c.rotate_in_place_angle,
          c.align_angle};
}

std::array<ParamBinding, 13> Bindings(Shadow& s) {
  return {{
      {"r_safety_factor", &s.r_safety_factor,
       "R = robot half-width * this (dimensionless), default 1.25"},
      {"d_f", &s.d_f, "safety distance D_f: free when enlarged distance >= D_f, m, default 1.0"},
      {"d_f_speed_gain", &s.d_f_speed_gain, "D_f grows by this * speed, s, default 0 (off)"},
      {"w_max", &s.w_max, "minimum valley width W_max (an angle), rad, default 0.1745 (10 deg)"},
      {"clip", &s.clip, "valley clipping of Sec. 4.2, 0 or 1, default 1"},
      {"clip_angle", &s.clip_angle,
       "fixed clip per side, rad; 0 = asin((R + D_f) / d_edge), default 0"},
      {"k1", &s.k1, "cost weight of |theta - heading|, 1/rad, default 1.0"},
      {"k2", &s.k2, "cost weight of |theta - goal bearing|, 1/rad, default 1.2"},
      {"v_max", &s.v_max, "speed cap ceiling, m/s, default 0.225"},
      {"a_brake", &s.a_brake, "deceleration of v = sqrt(2 a D), m/s^2, default 0.05"},
      {"lookahead", &s.lookahead, "target distance from the axle, m, default 1.0"},
      {"rotate_in_place_angle", &s.rotate_in_place_angle,
       "turn on the spot when the target is further off the heading, rad, default pi/2"},
      {"align_angle", &s.align_angle, "turning on the spot ends within this, rad, default 0.2"},
  }};
}

class VphPlanner final : public Planner {
 public:
  explicit VphPlanner(const VphConfig& config) : config_(config) {}

  bool Configure(const ParamMap& params, std::string* error) override {
    Shadow s = ToShadow(config_);
    const auto bindings = Bindings(s);
    if (!ApplyParams(bindings, params, error)) return false;
    if (s.clip != 0.0 && s.clip != 1.0) return Fail(error, "clip", s.clip, "0 or 1");
    VphConfig next{s.r_safety_factor, s.d_f, s.d_f_speed_gain, s.w_max, s.clip == 1.0,
                   s.clip_angle, s.k1, s.k2, s.v_max, s.a_brake, s.lookahead,
                   s.rotate_in_place_angle, s.align_angle};
    if (!next.Validate(error)) return false;
    config_ = next;
    return true;
  }

  ParamMap Parameters() const override {
    Shadow s = ToShadow(config_);
    return ReadParams(Bindings(s));
  }

  void Reset() override {
    diag_.Clear();
    has_last_pose_ = false;
    last_position_ = Vec2::Zero();
    last_time_s_ = 0.0;
    speed_mps_ = 0.0;
    rotating_ = false;
  }

  PlannerOutput Plan(const PlannerInput& in) override;

  const PlanDiagnostics& diagnostics() const override { return diag_; }

 private:
  void EstimateSpeed(const Pose2& pose, double time_s);
  // Turn on the spot toward a target `bearing` rad off the heading (seen from the axle)?
  // With hysteresis: once turning, until within align_angle (DEP's rule, see vph.h).
  Motion TurnOrTrack(double bearing);

  VphConfig config_;
  PlanDiagnostics diag_;
  // Scratch, reused so a warm planner does not allocate.
  std::vector<double> ranges_;
  std::vector<double> sines_;
  int sines_for_ = -1;  // beam count the sine table was built for
  std::vector<vph::Valley> runs_;
  // Odometry speed estimate for d_f_speed_gain (explicit state, cleared by Reset()).
  bool has_last_pose_ = false;
  Vec2 last_position_ = Vec2::Zero();
  double last_time_s_ = 0.0;
  double speed_mps_ = 0.0;
  bool rotating_ = false;  // turning on the spot until within align_angle
};

Motion VphPlanner::TurnOrTrack(double bearing) {
  rotating_ = std::abs(bearing) >
              (rotating_ ? config_.align_angle : config_.rotate_in_place_angle);
  return rotating_ ? Motion::kRotateInPlace : Motion::kTrack;
}

void VphPlanner::EstimateSpeed(const Pose2& pose, double time_s) {
  if (!std::isfinite(time_s)) return;
  if (has_last_pose_ && time_s > last_time_s_) {
    const double v = (pose.position() - last_position_).norm() / (time_s - last_time_s_);
    if (std::isfinite(v)) speed_mps_ = v;
  }
  has_last_pose_ = true;
  last_position_ = pose.position();
  last_time_s_ = time_s;
}

PlannerOutput VphPlanner::Plan(const PlannerInput& in) {
  diag_.Clear();
  PlannerOutput out;
  const RobotGeometry& robot = in.robot;
  const double radius = robot.half_width() * config_.r_safety_factor;
  if (!IsFinite(in.pose) || !IsFinite(in.goal) || !IsFinite(robot.lidar_mount) ||
      !std::isfinite(radius) || radius <= 0.0) {
    diag_.mode = "bad-input";
    out.target = IsFinite(in.pose) ? in.pose.position() : Vec2::Zero();
    out.motion = Motion::kStop;
    out.speed_cap_mps = 0.0;
    return out;
  }
  const int n = static_cast<int>(in.scan.size());
  if (n == 0) {  // nothing seen: nothing known to be free
    diag_.mode = "no-scan";
    out.target = in.pose.position();
    out.motion = Motion::kStop;
    out.speed_cap_mps = 0.0;
    return out;
  }
  EstimateSpeed(in.pose, in.time_s);
  const double d_f = vph::SafetyDistance(config_.d_f, config_.d_f_speed_gain, speed_mps_);
  const double yaw = robot.lidar_mount.theta;
  const double step = vph::BeamStep(n);

  // Step 1: enlarged histogram about the LiDAR.
  vph::SanitizeRanges(in.scan, &ranges_);
  if (sines_for_ != n) {
    vph::BuildSineTable(n, &sines_);
    sines_for_ = n;
  }
  vph::EnlargeHistogram(ranges_, radius, sines_, &diag_.histogram);
  const std::vector<double>& hist = diag_.histogram;

  // Steps 2-4: threshold, valleys of at least W_max, clipping.
  vph::FindValleys(hist, d_f, &runs_);
  vph::KeepWideValleys(runs_, n, config_.w_max, &diag_.valleys);
  for (const vph::Valley& v : diag_.valleys) {
    diag_.valleys_clipped.push_back(
        config_.clip ? vph::ClipValley(v, ranges_, radius, d_f, config_.clip_angle) : v);
  }

  // The goal as the LiDAR sees it; theta_goal in the robot frame for the cost.
  const Vec2 goal_lidar = ToLocal(robot.lidar_mount, ToLocal(in.pose, in.goal.position()));
  const double goal_range = goal_lidar.norm();
  const double goal_bearing_lidar =
      goal_range > 0.0 ? std::atan2(goal_lidar.y(), goal_lidar.x()) : 0.0;
  const double theta_goal = WrapAngle(goal_bearing_lidar + yaw);
  // Free distance straight ahead of the robot (the LiDAR-frame bearing of the heading).
  const double free_ahead = vph::FreeDistanceAlong(hist, -yaw);

  // The goal is within reach when no enlarged obstacle lies before it along its bearing.
  const double free_to_goal = vph::FreeDistanceAlong(hist, goal_bearing_lidar);
  if (goal_range <= free_to_goal) {
    diag_.mode = "goal";
    diag_.chosen_direction = theta_goal;
    out.target = in.goal.position();
    out.target_is_goal = true;
    const Vec2 to_goal = ToLocal(in.pose, in.goal.position());
    out.motion = TurnOrTrack(to_goal.norm() > 1e-9 ? std::atan2(to_goal.y(), to_goal.x()) : 0.0);
    out.speed_cap_mps =
        vph::SpeedCap(config_.v_max, config_.a_brake, std::min(free_to_goal, free_ahead));
    return out;
  }

  // Step 5: the least-cost direction; step 6: the speed law; step 7: the target.
  const auto along = [&](double theta, double distance) {
    return ToParent(in.pose, Vec2(distance * std::cos(theta), distance * std::sin(theta)));
  };
  const int beam =
      vph::ChooseBeam(diag_.valleys_clipped, n, yaw, theta_goal, config_.k1, config_.k2);
  if (beam >= 0) {
    const double theta = WrapAngle(static_cast<double>(beam) * step + yaw);
    const double d_sel = hist[beam];
    diag_.mode = "valley";
    diag_.chosen_direction = theta;
    out.target = along(theta, std::max(kMinTargetDistance, std::min(d_sel, config_.lookahead)));
    out.motion = TurnOrTrack(theta);  // the target lies at bearing theta from the axle
    out.speed_cap_mps =
        vph::SpeedCap(config_.v_max, config_.a_brake, std::min(d_sel, free_ahead));
    return out;
  }
  // No valley: stop and turn toward the freest side.
  const int freest = vph::FreestBeam(hist);
  const double theta = WrapAngle(static_cast<double>(freest) * step + yaw);
  diag_.mode = "turn-freest";
  diag_.chosen_direction = theta;
  out.target = along(theta, config_.lookahead);
  out.motion = Motion::kRotateInPlace;
  out.speed_cap_mps = 0.0;
  rotating_ = true;  // as DEP's fallback: once a valley opens, turn until aligned with it
  return out;
}

}  // namespace

bool VphConfig::Validate(std::string* error) const {
  constexpr double kPi = std::numbers::pi;
  if (!std::isfinite(r_safety_factor) || r_safety_factor < 1.0 || r_safety_factor > 5.0)
    return Fail(error, "r_safety_factor", r_safety_factor,
                "in [1, 5] (below 1 the enlarged robot is thinner than its body)");
  if (!FiniteAtLeast(d_f, 0.0)) return Fail(error, "d_f", d_f, "a finite distance >= 0 m");
  if (!FiniteAtLeast(d_f_speed_gain, 0.0))
    return Fail(error, "d_f_speed_gain", d_f_speed_gain, "a finite time >= 0 s");
  if (!std::isfinite(w_max) || w_max < 0.0 || w_max > 2.0 * kPi)
    return Fail(error, "w_max", w_max, "an angle in [0, 2 pi] rad");
  if (!std::isfinite(clip_angle) || clip_angle < 0.0 || clip_angle > 0.5 * kPi)
    return Fail(error, "clip_angle", clip_angle, "an angle in [0, pi/2] rad (0 = asin law)");
  if (!FiniteAtLeast(k1, 0.0)) return Fail(error, "k1", k1, "a finite weight >= 0 1/rad");
  if (!FiniteAtLeast(k2, 0.0)) return Fail(error, "k2", k2, "a finite weight >= 0 1/rad");
  if (k1 + k2 <= 0.0) return Fail(error, "k2", k2, "> 0 when k1 is 0 (k1 + k2 must be > 0)");
  if (!std::isfinite(v_max) || v_max <= 0.0)
    return Fail(error, "v_max", v_max, "a finite speed > 0 m/s");
  if (!std::isfinite(a_brake) || a_brake <= 0.0)
    return Fail(error, "a_brake", a_brake, "a finite deceleration > 0 m/s^2");
  if (!std::isfinite(lookahead) || lookahead < kMinTargetDistance || lookahead > 12.0)
    return Fail(error, "lookahead", lookahead, "a distance in [0.1, 12] m");
  if (!std::isfinite(rotate_in_place_angle) || rotate_in_place_angle <= 0.0 ||
      rotate_in_place_angle > kPi)
    return Fail(error, "rotate_in_place_angle", rotate_in_place_angle, "an angle in (0, pi] rad");
  if (!std::isfinite(align_angle) || align_angle <= 0.0 || align_angle > rotate_in_place_angle)
    return Fail(error, "align_angle", align_angle, "an angle in (0, rotate_in_place_angle] rad");
  return true;
}

std::unique_ptr<Planner> CreateVphPlanner() { return MakeVphPlanner(VphConfig{}); }

std::unique_ptr<Planner> CreateVphNoClipPlanner() {
  VphConfig config;
  config.clip = false;
  return MakeVphPlanner(config);
}

std::unique_ptr<Planner> MakeVphPlanner(const VphConfig& config) {
  return std::make_unique<VphPlanner>(config);
}

}  // namespace depbench::planners
