#include "sim/internal/odometry.h"

#include <cmath>
#include <numbers>

namespace depbench::sim::internal {

Odometry::Odometry(const OdometryConfig& config, const planners::RobotGeometry& truth,
                   const Pose2& start, std::uint64_t seed)
    : ticks_per_rev_(config.ticks_per_rev),
      tick_noise_(config.tick_noise),
      period_(1.0 / config.rate_hz),
      wheel_diameter_(2.0 * config.wheel_radius.value_or(truth.wheel_radius)),
      track_(config.axle_track.value_or(truth.axle_track)),
      rng_{Rng(StreamSeed(seed, static_cast<std::uint64_t>(Stream::kLeftEncoder))),
           Rng(StreamSeed(seed, static_cast<std::uint64_t>(Stream::kRightEncoder)))},
      pose_{start.x, start.y, planners::WrapAngle(start.theta)} {}

void Odometry::IntegrateWheels(double left_speed, double right_speed, double dt) {
  angle_[0] += left_speed * dt;
  angle_[1] += right_speed * dt;
}

std::int64_t Odometry::Ticks(int wheel) const {
  // A quadrature encoder counts whole ticks: floor, so a wheel turning backwards from 0
  // reads -1 as soon as it has moved at all.
  const double turns = angle_[wheel] / (2.0 * std::numbers::pi);
  return static_cast<std::int64_t>(std::floor(turns * ticks_per_rev_)) + tick_error_[wheel];
}

void Odometry::MaybeUpdate(double t) {
  // Due times are (k + 1) * period from t = 0; a relative tolerance of 1e-9 of the period
  // keeps a due time that equals a step time up to rounding in that step.
  const double due = static_cast<double>(updates_ + 1) * period_;
  if (t < due - 1e-9 * period_) return;
  ++updates_;
  if (tick_noise_ > 0.0) {
    for (int k = 0; k < 2; ++k) {  // a missed or an extra tick, kept from now on
      if (rng_[k].Uniform() < tick_noise_) tick_error_[k] += rng_[k].Uniform() < 0.5 ? -1 : 1;
    }
  }
  const std::int64_t ticks[2] = {Ticks(0), Ticks(1)};
  // Eq. (12) with NOTES.md's reading: Delta L, Delta R are wheel turns (ticks / ticks_per_rev),
  // pi D Delta the distance rolled; Euler step at the previous heading theta_k.
  const double turns_left = static_cast<double>(ticks[0] - last_ticks_[0]) / ticks_per_rev_;
  const double turns_right = static_cast<double>(ticks[1] - last_ticks_[1]) / ticks_per_rev_;
  const double pi_d = std::numbers::pi * wheel_diameter_;
  const double advance = 0.5 * pi_d * (turns_left + turns_right);
  const double turn = pi_d / track_ * (turns_right - turns_left);
  pose_.x += advance * std::cos(pose_.theta);
  pose_.y += advance * std::sin(pose_.theta);
  pose_.theta = planners::WrapAngle(pose_.theta + turn);
  const double elapsed = t - last_update_t_;
  yaw_rate_ = elapsed > 0.0 ? turn / elapsed : 0.0;
  last_update_t_ = t;
  last_ticks_[0] = ticks[0];
  last_ticks_[1] = ticks[1];
}

}  // namespace depbench::sim::internal
