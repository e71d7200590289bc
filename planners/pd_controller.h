// The paper's PD position and orientation controllers, Eqs. (5)-(11), Sec. 2.3.
#pragma once

#include <string>

#include "planners/geometry.h"

namespace depbench::planners {

struct PdConfig {
  /// Proportional gain: wheel-speed difference (rad/s) per radian of heading error. Paper: 1.1.
  double kp = 1.1;
  /// Derivative gain: wheel-speed difference (rad/s) per rad/s of heading-error rate. Paper: 0.5.
  double kd = 0.5;
  /// Constant forward wheel speed V_com, rad/s (a wheel speed, NOTES.md). Paper: 1.5.
  double v_com = 1.5;
  /// Distance to the goal in metres below which position control hands over to the
  /// orientation controller of Eq. (11). Not in the paper; 0.15 m is under a fifth of the
  /// robot's size and well above odometry noise over one control period.
  double goal_tolerance = 0.15;
  /// Heading error in radians below which the goal orientation counts as reached. Not in the
  /// paper; 0.05 rad (about 3 degrees).
  double heading_tolerance = 0.05;
  /// Controller update rate, Hz. Not in the paper (the ESP32's loop rate is not given);
  /// 50 Hz is a usual embedded motor-control rate and divides the 200 Hz physics step.
  double rate_hz = 50.0;

  /// False with a message naming the field when a value is out of range.
  bool Validate(std::string* error) const;
};

/// Wheel angular speed set-points, rad/s, positive rolls the robot forward.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

class PdController {
 public:
  explicit PdController(const PdConfig& config = {});

  void Reset();

  /// Position control, Eqs. (6)-(9) with NOTES.md's sign: e = wrap(beta - theta),
  /// w_com = kp e + kd de/dt, V_R = V + w_com, V_L = V - w_com, so positive e turns left
  /// (toward the target). `v_forward` is the forward wheel speed (V_com, or less under a
  /// planner's speed cap), rad/s. The derivative restarts at zero whenever the target
  /// moves, so a new target does not kick the wheels with a huge de/dt.
  WheelSpeeds Track(const Pose2& pose, const Vec2& target, double v_forward, double dt);

  /// Turn on the spot toward `target` (Eq. (6) with V = 0).
  WheelSpeeds Rotate(const Pose2& pose, const Vec2& target, double dt);

  /// Orientation control at the goal, Eqs. (10)-(11): w_com = kp (beta_g - theta) - kd omega,
  /// with `omega_rad_s` the robot's yaw rate and the error wrapped to (-pi, pi].
  WheelSpeeds Orient(const Pose2& pose, double goal_theta, double omega_rad_s) const;

  /// Heading error of the last Track/Rotate call, radians.
  double last_error() const { return last_error_; }

  const PdConfig& config() const { return config_; }

 private:
  PdConfig config_;
  bool has_last_ = false;
  Vec2 last_target_ = Vec2::Zero();
  double last_error_ = 0.0;
};

}  // namespace depbench::planners
