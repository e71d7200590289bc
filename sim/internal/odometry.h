// Wheel encoders and dead reckoning, Eq. (12) (docs/simulator.md, "Encoders and odometry").
#pragma once

#include <cstdint>

#include "planners/robot_geometry.h"
#include "sim/rng.h"
#include "sim/scenario.h"

namespace depbench::sim::internal {

class Odometry {
 public:
  /// `truth`: the robot's true geometry (used where the config leaves the nominal wheel
  /// radius or track out). `seed`: the run seed (streams kLeftEncoder, kRightEncoder).
  Odometry(const OdometryConfig& config, const planners::RobotGeometry& truth,
           const Pose2& start, std::uint64_t seed);

  /// Turns the wheels by speed * dt (rad/s, s): call once per physics step.
  void IntegrateWheels(double left_speed, double right_speed, double dt);

  /// Runs the dead-reckoning update when one is due at time `t` (s); at most one per call.
  void MaybeUpdate(double t);

  std::int64_t left_ticks() const { return Ticks(0); }
  std::int64_t right_ticks() const { return Ticks(1); }
  const Pose2& pose() const { return pose_; }
  double yaw_rate() const { return yaw_rate_; }
  double wheel_angle(int wheel) const { return angle_[wheel]; }

 private:
  std::int64_t Ticks(int wheel) const;

  int ticks_per_rev_;
  double tick_noise_;
  double period_;         // s between updates
  double wheel_diameter_; // m, nominal D of Eq. (12)
  double track_;          // m, nominal L of Eq. (12)
  Rng rng_[2];
  double angle_[2] = {0.0, 0.0};            // rad, true wheel angles
  std::int64_t tick_error_[2] = {0, 0};     // accumulated miscounted ticks
  std::int64_t last_ticks_[2] = {0, 0};     // ticks at the previous update
  std::int64_t updates_ = 0;                // updates done; the next is due at (updates_+1) period
  double last_update_t_ = 0.0;              // s
  Pose2 pose_;
  double yaw_rate_ = 0.0;                   // rad/s
};

}  // namespace depbench::sim::internal
