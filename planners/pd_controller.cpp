#include "planners/pd_controller.h"

#include <cmath>

namespace depbench::planners {

bool PdConfig::Validate(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!std::isfinite(kp) || kp <= 0.0) return fail("controller.kp must be a finite number > 0");
  if (!std::isfinite(kd) || kd < 0.0) return fail("controller.kd must be a finite number >= 0");
  if (!std::isfinite(v_com) || v_com <= 0.0)
    return fail("controller.v_com must be a finite wheel speed > 0 rad/s");
  if (!std::isfinite(goal_tolerance) || goal_tolerance <= 0.0)
    return fail("controller.goal_tolerance must be a finite distance > 0 m");
  if (!std::isfinite(heading_tolerance) || heading_tolerance <= 0.0 || heading_tolerance > 3.14)
    return fail("controller.heading_tolerance must be in (0, 3.14] rad");
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0)
    return fail("controller.rate_hz must be a finite rate > 0 Hz");
  return true;
}

PdController::PdController(const PdConfig& config) : config_(config) {}

void PdController::Reset() {
  has_last_ = false;
  last_target_ = Vec2::Zero();
  last_error_ = 0.0;
}

WheelSpeeds PdController::Track(const Pose2& pose, const Vec2& target, double v_forward,
                                double dt) {
  // Eq. (9) with atan2 so all four quadrants are right; Eq. (8) wrapped.
  const double beta = std::atan2(target.y() - pose.y, target.x() - pose.x);
  const double e = WrapAngle(beta - pose.theta);
  double e_dot = 0.0;
  if (has_last_ && target == last_target_ && dt > 0.0) {
    e_dot = WrapAngle(e - last_error_) / dt;
  }
  has_last_ = true;
  last_target_ = target;
  last_error_ = e;
  const double w_com = config_.kp * e + config_.kd * e_dot;  // Eq. (7)
  return WheelSpeeds{v_forward - w_com, v_forward + w_com};  // Eq. (6), NOTES.md sign
}

WheelSpeeds PdController::Rotate(const Pose2& pose, const Vec2& target, double dt) {
  return Track(pose, target, 0.0, dt);
}

WheelSpeeds PdController::Orient(const Pose2& pose, double goal_theta,
                                 double omega_rad_s) const {
  const double w_com = config_.kp * WrapAngle(goal_theta - pose.theta) - config_.kd * omega_rad_s;
  return WheelSpeeds{-w_com, w_com};  // Eq. (10): V_com(0) = 0
}

}  // namespace depbench::planners
